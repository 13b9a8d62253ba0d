#pragma once

#include <cmath>
#include <glm/common.hpp>
#include <optional>

#include "geometry/ray.h"

namespace glint {

/// A triangle by its three corners.
struct Triangle {
    glm::vec3 p0, p1, p2;
};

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

/// Inline: it is part of every traversal's per-ray set-up.
inline RayFrame make_ray_frame(const Ray& ray) {
    RayFrame f;
    f.origin = ray.origin;
    f.dir = ray.dir;
    const glm::vec3 a = glm::abs(ray.dir);
    f.kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    f.kx = f.kz == 2 ? 0 : f.kz + 1;
    f.ky = f.kx == 2 ? 0 : f.kx + 1;
    f.shear_x = -ray.dir[f.kx] / ray.dir[f.kz];
    f.shear_y = -ray.dir[f.ky] / ray.dir[f.kz];
    f.shear_z = 1.0f / ray.dir[f.kz];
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
