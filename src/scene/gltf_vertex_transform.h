#pragma once

// Internal to the glTF loader: how a linear map moves a vertex's normal and tangent, written
// once for node transforms and skin matrices alike.

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

namespace glint::gltf {

/// Normals stay perpendicular to the surface under the inverse transpose, not the map itself.
inline glm::mat3 normal_matrix(const glm::mat3& linear) {
    return glm::transpose(glm::inverse(linear));
}

/// A tangent is a direction on the surface, so transformed by the linear part itself and
/// re-normalised. A mirroring map flips the bitangent sign: cross(M^-T n, M t) turns against
/// M b when det M < 0.
inline glm::vec4 transform_tangent(const glm::mat3& linear, const glm::vec4& t, bool mirrored) {
    const glm::vec3 d = linear * glm::vec3(t);
    const float len = glm::length(d);
    if (!(len > 0.0f) || !std::isfinite(len)) return glm::vec4(0, 0, 0, 1);
    return glm::vec4(d / len, mirrored ? -t.w : t.w);
}

}  // namespace glint::gltf
