#pragma once

#include <immintrin.h>

#include <cmath>
#include <glm/common.hpp>
#include <optional>

#include "geometry/aabb.h"
#include "geometry/finite.h"
#include "geometry/ray.h"

namespace glint {

/// A triangle by its three corners.
struct Triangle {
    glm::vec3 p0, p1, p2;
};

/// Whether all three corners are finite (a triangle with a NaN or infinite corner can never be
/// hit).
inline bool is_finite(const Triangle& t) {
    return is_finite(t.p0) && is_finite(t.p1) && is_finite(t.p2);
}

/// The smallest box that holds the triangle.
inline Aabb bounds_of(const Triangle& t) {
    Aabb box;
    box.extend(t.p0);
    box.extend(t.p1);
    box.extend(t.p2);
    return box;
}

/// Where a ray meets a triangle: the distance t along the ray and the barycentrics (u, v) of
/// p1 and p2 (p0's weight is 1 - u - v).
struct TriangleHit {
    float t, u, v;
};

/// The twelve steps of INTERSECTOR.md, literally and in double precision: the oracle for tests.
/// Accepts t in [ray.t_min, ray.t_max]; edges are inclusive; "D0 ≈ 0" is judged relative to the
/// size of the operands (|D0| <= 1e-12 |Q| |B| |C|), so the test does not depend on scene scale.
std::optional<TriangleHit> intersect_reference(const Triangle& tri, const Ray& ray);

/// A triangle prepared for the production intersector: corners plus the precomputed
/// (unnormalised) normal N = (p1 - p0) x (p2 - p0), which gives t.
struct PreparedTriangle {
    glm::vec3 p0, p1, p2;
    glm::vec3 n;
};

PreparedTriangle prepare(const Triangle& tri);

/// Per-ray constants of the production intersector, computed once per ray and shared by every
/// triangle test: the axis permutation that makes |dir| largest along the third axis, and the
/// shear that maps dir to (0, 0, 1) in that basis (shear_z = 1 / dir[kz] scales the third axis
/// so that a corner's sheared z is its distance along the ray).
struct RayFrame {
    glm::vec3 origin;
    glm::vec3 dir;
    int kx, ky, kz;
    float shear_x, shear_y, shear_z;
};

/// Inline: it is part of every traversal's per-ray set-up, so it is cheap: std::abs (one
/// instruction each, where glm::abs compiled to compares) and one SSE division for the shear
/// (each lane the IEEE quotient a scalar division gives).
inline RayFrame make_ray_frame(const Ray& ray) {
    RayFrame f;
    f.origin = ray.origin;
    f.dir = ray.dir;
    const float ax = std::abs(ray.dir.x), ay = std::abs(ray.dir.y), az = std::abs(ray.dir.z);
    f.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    f.kx = f.kz == 2 ? 0 : f.kz + 1;
    f.ky = f.kx == 2 ? 0 : f.kx + 1;
    // shear = (-d[kx], -d[ky], 1) / d[kz].
    alignas(16) float shear[4];
    _mm_store_ps(shear, _mm_div_ps(_mm_setr_ps(-ray.dir[f.kx], -ray.dir[f.ky], 1.0f, 1.0f),
                                   _mm_set1_ps(ray.dir[f.kz])));
    f.shear_x = shear[0], f.shear_y = shear[1], f.shear_z = shear[2];
    return f;
}

/// Whether t lies on a segment that starts at t_min: t >= t_min, except that a segment from 0
/// excludes 0 itself. A hit at t = 0 is the ray's own origin up to rounding: a ray leaving a
/// surface at a coordinate of exactly 0 is offset from it by a subnormal only, and its own
/// triangle's t then rounds to 0 of either sign, where it must not be hit.
inline bool past_start(float t, float t_min) {
    return t > t_min || (t == t_min && t_min != 0.0f);
}

/// The production intersector: Cramer's rule arranged per edge so that it is watertight, for
/// t in [t_min, t_max]. See triangle.cpp for the derivation and the three documented choices.
std::optional<TriangleHit> intersect(const PreparedTriangle& tri, const RayFrame& ray, float t_min,
                                     float t_max);

/// Convenience form for one-off tests; traversal code prepares triangles once and builds the
/// RayFrame once per ray.
inline std::optional<TriangleHit> intersect(const Triangle& tri, const Ray& ray) {
    return intersect(prepare(tri), make_ray_frame(ray), ray.t_min, ray.t_max);
}

}  // namespace glint
