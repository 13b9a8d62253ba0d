#include "scene/gltf_instancing.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>

#include "scene/gltf_accessors.h"
#include "scene/gltf_json.h"

namespace glint::gltf {

std::optional<std::vector<glm::mat4>> instance_transforms(const Context& ctx, int node) {
    const auto ext = ctx.model.nodes[std::size_t(node)].extensions.find("EXT_mesh_gpu_instancing");
    if (ext == ctx.model.nodes[std::size_t(node)].extensions.end()) return std::nullopt;
    const std::string where = "node " + std::to_string(node) + ": EXT_mesh_gpu_instancing";
    const tinygltf::Value& attributes = member(ext->second, "attributes");
    if (!attributes.IsObject()) ctx.fail(where + ": no attributes");

    // Each attribute's values, and the one instance count they must share.
    std::size_t count = 0;
    bool counted = false;
    auto read = [&](const char* name, int components) {
        std::vector<float> values;
        if (!attributes.Has(name)) return values;
        const tinygltf::Value& ref = attributes.Get(name);
        const std::optional<std::size_t> accessor =
            index_below(ref, double(ctx.model.accessors.size()));
        if (!accessor)
            ctx.fail(where + ": " + name + " accessor " + number(number_or(ref, -1.0f)) +
                     " does not exist");
        values = read_floats(ctx, int(*accessor), components);
        const std::size_t n = values.size() / std::size_t(components);
        if (counted && n != count)
            ctx.fail(where + ": " + name + " has " + std::to_string(n) + " instances, not " +
                     std::to_string(count) + " as the attributes before it");
        count = n;
        counted = true;
        return values;
    };
    const std::vector<float> t = read("TRANSLATION", 3);
    const std::vector<float> r = read("ROTATION", 4);
    const std::vector<float> s = read("SCALE", 3);
    if (!counted) ctx.fail(where + ": none of TRANSLATION, ROTATION and SCALE");

    std::vector<glm::mat4> out;
    out.reserve(count);
    std::size_t skipped = 0;
    for (std::size_t k = 0; k < count; ++k) {
        // An instance at a NaN or infinite place cannot be drawn: dropped, as a mesh's
        // triangles with such corners are, and said once.
        bool finite = true;
        for (const std::vector<float>* v : {&t, &s})
            for (std::size_t c = 0; c < 3 && !v->empty(); ++c)
                finite = finite && std::isfinite((*v)[3 * k + c]);
        if (!finite) {
            ++skipped;
            continue;
        }
        glm::mat4 m(1.0f);
        if (!t.empty()) m = glm::translate(m, glm::vec3(t[3 * k], t[3 * k + 1], t[3 * k + 2]));
        if (!r.empty()) {
            // glTF stores x, y, z, w; a zero quaternion has no rotation to normalize to.
            const glm::quat q(r[4 * k + 3], r[4 * k], r[4 * k + 1], r[4 * k + 2]);
            const float len = glm::length(q);
            if (!(len > 0.0f) || !std::isfinite(len))
                ctx.fail(where + ": instance " + std::to_string(k) +
                         ": ROTATION has zero or non-finite length");
            m *= glm::mat4_cast(q / len);
        }
        if (!s.empty()) m = glm::scale(m, glm::vec3(s[3 * k], s[3 * k + 1], s[3 * k + 2]));
        out.push_back(m);
    }
    if (skipped > 0)
        ctx.warn(where + ": " + std::to_string(skipped) + " of " + std::to_string(count) +
                 " instances with a NaN or infinite TRANSLATION or SCALE skipped");
    return out;
}

}  // namespace glint::gltf
