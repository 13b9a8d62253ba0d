#include "scene/tangents.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace glint {
namespace {

glm::vec3 unit_or_zero(const glm::vec3& v) {
    const float len = glm::length(v);
    return len > 1e-20f && std::isfinite(len) ? v / len : glm::vec3(0.0f);
}

/// v without its component along the unit n, normalised; zero when (next to) nothing is left,
/// since the remainder of a v along n is rounding noise, not a direction.
glm::vec3 tangential(const glm::vec3& v, const glm::vec3& n) {
    const glm::vec3 t = v - n * glm::dot(n, v);
    return glm::length(t) > 1e-3f * glm::length(v) ? unit_or_zero(t) : glm::vec3(0.0f);
}

/// The angle between the unit directions of a and b.
float corner_angle(const glm::vec3& a, const glm::vec3& b) {
    const float la = glm::length(a), lb = glm::length(b);
    if (!(la > 0.0f && lb > 0.0f)) return 0.0f;
    return std::acos(glm::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
}

}  // namespace

std::vector<glm::vec4> generate_tangents(const std::vector<glm::vec3>& positions,
                                         const std::vector<glm::vec3>& normals,
                                         const std::vector<glm::vec2>& uvs,
                                         const std::vector<glm::uvec3>& triangles) {
    const std::size_t n = positions.size();
    std::vector<glm::vec3> tangent_sum(n, glm::vec3(0.0f)), bitangent_sum(n, glm::vec3(0.0f));
    std::vector<glm::vec3> normal(n, glm::vec3(0.0f));
    for (std::size_t v = 0; v < normals.size() && v < n; ++v) normal[v] = unit_or_zero(normals[v]);
    for (const glm::uvec3& t : triangles) {
        const glm::vec3 p[3] = {positions[t.x], positions[t.y], positions[t.z]};
        const glm::vec2 uv[3] = {uvs[t.x], uvs[t.y], uvs[t.z]};
        const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
        const glm::vec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 0.0f) || !std::isfinite(det)) continue;
        // dP/du and dP/dv of the triangle's affine UV map.
        const glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det;
        const glm::vec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
        if (normals.empty()) {
            const glm::vec3 face = unit_or_zero(glm::cross(e1, e2));
            for (int k = 0; k < 3; ++k) normal[t[k]] = face;
        }
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = t[k];
            const float w = corner_angle(p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]);
            tangent_sum[v] += w * tangential(dpdu, normal[v]);
            bitangent_sum[v] += w * tangential(dpdv, normal[v]);
        }
    }
    std::vector<glm::vec4> out(n, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t v = 0; v < n; ++v) {
        const glm::vec3 t = tangential(tangent_sum[v], normal[v]);
        if (t == glm::vec3(0.0f)) continue;
        // glTF's bitangent cross(n, t) * w points along -dP/dv.
        const float w = glm::dot(glm::cross(normal[v], t), bitangent_sum[v]) > 0.0f ? -1.0f : 1.0f;
        out[v] = glm::vec4(t, w);
    }
    return out;
}

}  // namespace glint
