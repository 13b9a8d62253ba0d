#include "scene/gltf_morph_targets.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "scene/gltf_accessors.h"

namespace glint::gltf {
namespace {

/// Accessor `index` as vec3s, which must number `vertices`.
std::vector<glm::vec3> read_deltas(const Context& ctx, int index, std::size_t vertices,
                                   const std::string& who, const char* name) {
    const std::vector<float> f = read_floats(ctx, index, 3);
    if (f.size() / 3 != vertices)
        ctx.fail(who + ": " + name + " has " + std::to_string(f.size() / 3) + " values for " +
                 std::to_string(vertices) + " vertices");
    std::vector<glm::vec3> out(vertices);
    for (std::size_t i = 0; i < vertices; ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
    return out;
}

/// v / |v|, or v itself when it has no direction to keep.
template <typename Vec>
Vec normalized_or_kept(const Vec& v) {
    const float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : v;
}

}  // namespace

std::vector<MorphTarget> read_morph_targets(const Context& ctx, const tinygltf::Primitive& prim,
                                            std::size_t vertices, bool has_normals,
                                            bool has_tangents, const std::string& who) {
    std::vector<MorphTarget> out(prim.targets.size());
    for (std::size_t t = 0; t < prim.targets.size(); ++t) {
        const std::string target_who = who + ": morph target " + std::to_string(t);
        for (const auto& [name, accessor] : prim.targets[t]) {
            if (name == "POSITION")
                out[t].positions = read_deltas(ctx, accessor, vertices, target_who, "POSITION");
            else if (name == "NORMAL" && has_normals)
                out[t].normals = read_deltas(ctx, accessor, vertices, target_who, "NORMAL");
            // A TANGENT delta is a VEC3: the bitangent sign does not morph (glTF 3.7.2.2).
            else if (name == "TANGENT" && has_tangents)
                out[t].tangents = read_deltas(ctx, accessor, vertices, target_who, "TANGENT");
        }
    }
    return out;
}

std::vector<float> morph_weights(const Context& ctx, int node, std::size_t targets) {
    const tinygltf::Node& n = ctx.model.nodes[node];
    const tinygltf::Mesh& mesh = ctx.model.meshes[n.mesh];
    const bool own = !n.weights.empty();
    const std::vector<double>& given = own ? n.weights : mesh.weights;
    if (given.empty()) return std::vector<float>(targets, 0.0f);
    if (given.size() != targets)
        ctx.fail("node " + std::to_string(node) + ": " +
                 (own ? "the node's" : mesh_name(ctx.model, n.mesh) + "'s") + " weights have " +
                 std::to_string(given.size()) + " values, and its primitives have " +
                 std::to_string(targets) + " morph targets");
    return std::vector<float>(given.begin(), given.end());
}

void apply_morph(const std::vector<MorphTarget>& targets, const std::vector<float>& weights,
                 std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals,
                 std::vector<glm::vec4>& tangents) {
    bool moved_normals = false, moved_tangents = false;
    for (std::size_t t = 0; t < targets.size(); ++t) {
        const float w = weights[t];
        if (w == 0.0f) continue;
        const MorphTarget& target = targets[t];
        for (std::size_t i = 0; i < target.positions.size(); ++i)
            positions[i] += w * target.positions[i];
        for (std::size_t i = 0; i < target.normals.size(); ++i) normals[i] += w * target.normals[i];
        for (std::size_t i = 0; i < target.tangents.size(); ++i)
            tangents[i] += glm::vec4(w * target.tangents[i], 0.0f);
        moved_normals = moved_normals || !target.normals.empty();
        moved_tangents = moved_tangents || !target.tangents.empty();
    }
    if (moved_normals)
        for (glm::vec3& n : normals) n = normalized_or_kept(n);
    if (moved_tangents)
        for (glm::vec4& t : tangents) t = glm::vec4(normalized_or_kept(glm::vec3(t)), t.w);
}

}  // namespace glint::gltf
