#include "scene/gltf_skins.h"

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "geometry/transform.h"
#include "scene/gltf_accessors.h"

namespace glint::gltf {
namespace {

/// How far from 1 a vertex's weights may sum before it is worth a warning: the rounding of
/// its normalized integer weights (half a step each), plus float noise.
float sum_tolerance(const tinygltf::Model& model, int accessor) {
    const int type = model.accessors[accessor].componentType;
    const float half_step = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 0.5f / 255.0f
                            : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0.5f / 65535.0f
                                                                             : 0.0f;
    return 4.0f * half_step + 1e-3f;
}

}  // namespace

SkinInfluences read_skin_influences(const Context& ctx, const tinygltf::Primitive& prim,
                                    std::size_t vertices, const std::string& who,
                                    std::size_t& unnormalized) {
    SkinInfluences out;
    std::vector<std::vector<float>> joint_sets, weight_sets;
    float tolerance = 0.0f;
    for (int set = 0;; ++set) {
        const std::string joints_name = "JOINTS_" + std::to_string(set);
        const std::string weights_name = "WEIGHTS_" + std::to_string(set);
        const auto j = prim.attributes.find(joints_name);
        const auto w = prim.attributes.find(weights_name);
        if (j == prim.attributes.end() && w == prim.attributes.end()) break;
        if (j == prim.attributes.end() || w == prim.attributes.end())
            ctx.fail(who + ": " + (j == prim.attributes.end() ? weights_name : joints_name) +
                     " without " + (j == prim.attributes.end() ? joints_name : weights_name));
        joint_sets.push_back(read_floats(ctx, j->second, 4));
        weight_sets.push_back(read_floats(ctx, w->second, 4));
        for (const auto& [name, values] : {std::pair{&joints_name, &joint_sets.back()},
                                           std::pair{&weights_name, &weight_sets.back()}})
            check_vertex_count(ctx, values->size() / 4, vertices, who, *name);
        tolerance += sum_tolerance(ctx.model, w->second);
    }
    if (joint_sets.empty()) return out;
    out.per_vertex = 4 * joint_sets.size();
    out.joints.resize(vertices * out.per_vertex);
    out.weights.resize(vertices * out.per_vertex);
    for (std::size_t v = 0; v < vertices; ++v) {
        float sum = 0.0f;
        for (std::size_t s = 0; s < joint_sets.size(); ++s)
            for (std::size_t c = 0; c < 4; ++c) {
                const std::size_t k = v * out.per_vertex + 4 * s + c;
                const float joint = joint_sets[s][4 * v + c], weight = weight_sets[s][4 * v + c];
                // Unsigned bytes and shorts always pass; a float JOINTS_n (which glTF does not
                // allow) must still hold indices before it is cast to one.
                if (!(joint >= 0.0f && joint < 65536.0f && joint == std::floor(joint)))
                    ctx.fail(who + ": JOINTS_" + std::to_string(s) + " of vertex " +
                             std::to_string(v) + " is " + number(joint) +
                             ", which is not a joint index");
                if (!std::isfinite(weight))
                    ctx.fail(who + ": WEIGHTS_" + std::to_string(s) + " of vertex " +
                             std::to_string(v) + " is not finite");
                out.joints[k] = uint32_t(joint);
                out.weights[k] = weight;
                sum += out.weights[k];
            }
        if (!(std::abs(sum - 1.0f) <= tolerance)) ++unnormalized;
        if (sum > 0.0f && std::isfinite(sum))
            for (std::size_t k = 0; k < out.per_vertex; ++k)
                out.weights[v * out.per_vertex + k] /= sum;
    }
    return out;
}

std::vector<glm::mat4> joint_matrices(const Context& ctx, int skin,
                                      const std::vector<glm::mat4>& worlds) {
    const std::string who = "skin " + std::to_string(skin);
    if (skin < 0 || std::size_t(skin) >= ctx.model.skins.size()) ctx.fail(who + " does not exist");
    const tinygltf::Skin& s = ctx.model.skins[skin];
    std::vector<float> inverse_bind;
    if (s.inverseBindMatrices >= 0) {
        inverse_bind = read_floats(ctx, s.inverseBindMatrices, 16);
        if (inverse_bind.size() / 16 != s.joints.size())
            ctx.fail(who + ": inverseBindMatrices has " + std::to_string(inverse_bind.size() / 16) +
                     " matrices for " + std::to_string(s.joints.size()) + " joints");
    }
    std::vector<glm::mat4> out(s.joints.size());
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        const int node = s.joints[j];
        if (node < 0 || std::size_t(node) >= worlds.size())
            ctx.fail(who + ": joint " + std::to_string(j) + " is node " + std::to_string(node) +
                     ", which does not exist");
        out[j] = worlds[node] *
                 (inverse_bind.empty() ? glm::mat4(1) : glm::make_mat4(&inverse_bind[16 * j]));
    }
    return out;
}

void apply_skin(const Context& ctx, const SkinInfluences& influences,
                const std::vector<glm::mat4>& joints, int skin, const std::string& who,
                std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals,
                std::vector<glm::vec4>& tangents, std::vector<uint8_t>& mirrored) {
    const std::size_t n = influences.per_vertex;
    mirrored.assign(positions.size(), 0);
    for (std::size_t v = 0; v < positions.size(); ++v) {
        glm::mat4 blend(0.0f);
        bool any = false;
        for (std::size_t k = v * n; k < v * n + n; ++k) {
            const float w = influences.weights[k];
            if (w == 0.0f) continue;  // glTF lets unused influences name any joint.
            const uint32_t j = influences.joints[k];
            if (j >= joints.size())
                ctx.fail(who + ": vertex " + std::to_string(v) + " has JOINTS_" +
                         std::to_string((k - v * n) / 4) + " joint " + std::to_string(j) +
                         ", past skin " + std::to_string(skin) + "'s " +
                         std::to_string(joints.size()) + " joints");
            blend += w * joints[j];
            any = true;
        }
        if (!any) blend = glm::mat4(1);
        const glm::mat3 linear(blend);
        const bool mirror = glm::determinant(linear) < 0.0f;
        mirrored[v] = mirror;
        positions[v] = glm::vec3(blend * glm::vec4(positions[v], 1.0f));
        if (!normals.empty()) {
            const glm::vec3 nrm = normal_matrix(linear) * normals[v];
            const float len = glm::length(nrm);
            normals[v] = len > 0.0f && std::isfinite(len) ? nrm / len : glm::vec3(0);
        }
        if (!tangents.empty()) tangents[v] = transform_tangent(linear, tangents[v], mirror);
    }
}

}  // namespace glint::gltf
