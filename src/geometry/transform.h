#pragma once

// How an affine map moves points, boxes, normals and tangents: written once for node
// transforms, skin matrices and instances alike.

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>
#include <utility>

#include "geometry/aabb.h"
#include "geometry/triangle.h"

namespace glint {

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

/// The point p moved by the affine map m.
inline glm::vec3 transform_point(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

/// The box around the eight corners of `box` moved by m (empty stays empty).
inline Aabb transform_box(const glm::mat4& m, const Aabb& box) {
    Aabb out;
    if (box.empty()) return out;
    for (int k = 0; k < 8; ++k)
        out.extend(transform_point(m, {k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y,
                                       k & 4 ? box.hi.z : box.lo.z}));
    return out;
}

/// An affine map in the forms that move a vertex's attributes: points by the map, normals by
/// the inverse transpose, tangents by the linear part. A mirroring map also turns
/// counter-clockwise corners clockwise (glTF 3.7.4), so winding() swaps two of them back.
struct VertexTransform {
    explicit VertexTransform(const glm::mat4& m)
        : affine(m),
          linear(m),
          normals(normal_matrix(linear)),
          mirrored(glm::determinant(linear) < 0.0f) {}

    glm::vec3 point(const glm::vec3& p) const { return transform_point(affine, p); }
    /// The unit normal, or 0 when it has no direction.
    glm::vec3 normal(const glm::vec3& n) const {
        const glm::vec3 m = normals * n;
        const float len = glm::length(m);
        return len > 0.0f && std::isfinite(len) ? m / len : glm::vec3(0.0f);
    }
    glm::vec4 tangent(const glm::vec4& t) const { return transform_tangent(linear, t, mirrored); }
    template <class Corners>
    Corners winding(Corners t) const {
        if (mirrored) std::swap(t[1], t[2]);
        return t;
    }
    /// The triangle's corners moved, counter-clockwise around its front as before the map.
    Triangle triangle(const Triangle& t) const {
        const Triangle moved{point(t.p0), point(t.p1), point(t.p2)};
        return mirrored ? Triangle{moved.p0, moved.p2, moved.p1} : moved;
    }

    glm::mat4 affine;
    glm::mat3 linear, normals;
    bool mirrored;
};

}  // namespace glint
