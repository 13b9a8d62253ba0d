#pragma once

#include <immintrin.h>

#include <algorithm>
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

/// Whether edge values put the ray inside the triangle: all of one sign, edges inclusive (a NaN
/// fails).
template <typename T>
inline bool edges_inside(T e0, T e1, T e2) {
    return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
}

/// Choice 4 of the production intersector (triangle.cpp): its hit from the sheared corners
/// (x, y across the ray, z along it) with the edge values, their sum and the barycentrics in
/// double, for a triangle whose float edge values include a 0 or sum to less than the smallest
/// normal float. t_plane is the plane form of t, as intersect() computes it. Inline, because
/// the packet kernels use it on their rare lanes and a call there costs every ray.
[[gnu::always_inline]] inline std::optional<TriangleHit> hit_from_exact_edges(
    const float x[3], const float y[3], const float z[3], float t_plane, float t_min, float t_max) {
    auto edge = [&](int i, int j) { return double(x[i]) * y[j] - double(y[i]) * x[j]; };
    const double e0 = edge(1, 2), e1 = edge(2, 0), e2 = edge(0, 1);
    if (!edges_inside(e0, e1, e2)) return std::nullopt;
    const double sum = e0 + e1 + e2;
    if (sum == 0.0) return std::nullopt;
    const double inv = 1.0 / sum;
    const float t_bary = float(((e0 * z[0] + e1 * z[1]) + e2 * z[2]) * inv);
    const float z_lo = std::min(std::min(z[0], z[1]), z[2]);
    const float z_hi = std::max(std::max(z[0], z[1]), z[2]);
    const float t = t_plane >= z_lo && t_plane <= z_hi ? t_plane : t_bary;
    if (!(past_start(t, t_min) && t <= t_max)) return std::nullopt;
    return TriangleHit{t, float(e1 * inv), float(e2 * inv)};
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
