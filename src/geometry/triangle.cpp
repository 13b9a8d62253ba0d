#include "geometry/triangle.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace glint {
namespace {

/// det[c0 c1 c2] = c0 . (c1 x c2), the scalar triple product, in any precision.
template <typename V>
auto det3(const V& c0, const V& c1, const V& c2) {
    return glm::dot(c0, glm::cross(c1, c2));
}

}  // namespace

std::optional<TriangleHit> intersect_reference(const Triangle& tri, const Ray& ray) {
    using dvec3 = glm::dvec3;
    const dvec3 S(ray.origin), Q(ray.dir);
    const dvec3 P0(tri.p0), P1(tri.p1), P2(tri.p2);
    const dvec3 A = -Q, B = P1 - P0, C = P2 - P0, D = S - P0;

    // 1-2. D0; near zero means the ray is parallel to the triangle's plane.
    const double d0 = det3(A, B, C);
    const double scale = glm::length(Q) * glm::length(B) * glm::length(C);
    if (!(std::abs(d0) > 1e-12 * scale)) return std::nullopt;
    // 3-5. t* = Dt / D0, rejected outside the ray segment (the brief's t* < 0 generalised).
    const double t = det3(D, B, C) / d0;
    if (!(t >= ray.t_min && t <= ray.t_max)) return std::nullopt;
    // 6-8. u* = Du / D0.
    const double u = det3(A, D, C) / d0;
    if (!(u >= 0.0 && u <= 1.0)) return std::nullopt;
    // 9-11. v* = Dv / D0.
    const double v = det3(A, B, D) / d0;
    if (!(v >= 0.0 && v <= 1.0 - u)) return std::nullopt;
    // 12. The hit, with barycentrics (1 - u - v, u, v).
    return TriangleHit{float(t), float(u), float(v)};
}

// The normal, which gives t, is computed in double and rounded once. In float, the cross
// product of two long, nearly parallel edges (p0 at the sharp tip of a needle) cancels: on a
// 5 x 0.001 needle its direction came out 2e-4 rad wrong, which puts the plane used for t
// 1e-3 off at the needle's far end. In double it is good to an ulp of each component.
PreparedTriangle prepare(const Triangle& tri) {
    const glm::dvec3 p0(tri.p0), p1(tri.p1), p2(tri.p2);
    return {tri.p0, tri.p1, tri.p2, glm::vec3(glm::cross(p1 - p0, p2 - p0))};
}

// Derivation. Cramer's determinants of INTERSECTOR.md (columns A = -Q, B = P1 - P0,
// C = P2 - P0, D = S - P0) become, with the corners taken relative to the ray origin
// (a = P0 - S, b = P1 - S, c = P2 - S) and by multilinearity,
//     Du = -e1,   Dv = -e2,   D0 = -(e0 + e1 + e2),   with e0 = det[Q b c], e1 = det[Q c a],
//     e2 = det[Q a b]
// so u* = e1 / (e0 + e1 + e2) and v* = e2 / (e0 + e1 + e2): one triple product per edge, each
// depending only on its edge's two corners and the ray. A determinant is unchanged by a shear
// of determinant 1 up to a factor common to the whole ray, so each det[Q x y] is evaluated in
// the ray's own basis (permuted so Q's largest component comes last, then sheared so that
// Q = (0, 0, 1)), where it is the 2x2 determinant x'_x y'_y - x'_y y'_x of the sheared corners.
// That keeps the operands small (distances from the ray, not from its origin), so precision
// does not decay with the square of the viewing distance as the plain 3x3 form does.
//
// Watertightness: each corner is sheared once per ray, by the same operations in every
// triangle, and swapping an edge's corners negates its 2x2 determinant exactly in IEEE
// arithmetic (products commute, x - y = -(y - x); the build disables FMA contraction, which
// would break that symmetry). Two triangles sharing an edge therefore see exactly opposite
// values for it, and a ray through the edge enters one of them, or both when the value is 0.
//
// Choice 1, the determinant threshold: inside the triangle all three e have one sign, so
// D0 = -(e0 + e1 + e2) cannot suffer cancellation there, and only D0 == 0 exactly (a ray in the
// triangle's plane, or a degenerate triangle) is rejected. No epsilon, so no scale dependence.
// Choice 2, edges are inclusive (e == 0 passes), so shared edges and vertices are closed.
// Choice 3, t: two forms of Cramer's t* = Dt / D0, each good where the other is weak.
//  - The plane form (a . N) / (Q . N), from the precomputed normal, is accurate to a few ulps
//    of the hit's distance whatever the triangle's shape. But for a ray almost in the plane
//    both dot products are rounding noise, and their ratio is anything: a ray grazing along an
//    edge was reported hitting at t ~ 0, behind all three corners.
//  - The barycentric form (e0 z0 + e1 z1 + e2 z2) / (e0 + e1 + e2) with z = shear_z (corner -
//    S)[kz], each corner's distance along the ray (pbrt-v4's), has weights of one sign for a
//    hit, so it always lies between the corners' distances. Its error is the weights' error
//    times the triangle's extent in depth, so on a long needle hit near one end it is far off
//    the plane (1e-3 at t = 0.02 on a 5-long needle).
// Any true hit lies between the nearest and the farthest corner, so the plane form is taken
// when it does and the barycentric form otherwise (a NaN or infinite plane t included). The
// result is accepted for t in [t_min, t_max] (but not t = 0 for t_min = 0, see past_start);
// every comparison is written so that NaN fails it: NaN rays miss.
// Choice 4, a float e of exactly 0, or a sum below the smallest normal float, sends the test
// to double (hit_from_exact_edges). A product of two sheared coordinates can underflow (2^-24
// times a subnormal is below the smallest float), which made a ray just outside a nearly flat
// triangle near 0 read as on its edge, and hit it; and the reciprocal of a subnormal sum
// overflows, which made u = 0 * inf = NaN. A nonzero float e has the exact sign already
// (rounding is monotonic: it can take a difference to 0, never across it), and in double the
// products are exact, so the inside test is exact on both paths and neighbours still meet
// watertight.
std::optional<TriangleHit> intersect(const PreparedTriangle& tri, const RayFrame& ray, float t_min,
                                     float t_max) {
    const glm::vec3 a = tri.p0 - ray.origin;
    const glm::vec3 b = tri.p1 - ray.origin;
    const glm::vec3 c = tri.p2 - ray.origin;
    // Sheared 2D corners.
    const float ax = a[ray.kx] + ray.shear_x * a[ray.kz], ay = a[ray.ky] + ray.shear_y * a[ray.kz];
    const float bx = b[ray.kx] + ray.shear_x * b[ray.kz], by = b[ray.ky] + ray.shear_y * b[ray.kz];
    const float cx = c[ray.kx] + ray.shear_x * c[ray.kz], cy = c[ray.ky] + ray.shear_y * c[ray.kz];
    const float e0 = bx * cy - by * cx;
    const float e1 = cx * ay - cy * ax;
    const float e2 = ax * by - ay * bx;
    if (!edges_inside(e0, e1, e2)) return std::nullopt;
    const float sum = e0 + e1 + e2;
    const float az = ray.shear_z * a[ray.kz], bz = ray.shear_z * b[ray.kz],
                cz = ray.shear_z * c[ray.kz];
    const float t_plane = glm::dot(a, tri.n) / glm::dot(ray.dir, tri.n);
    if (e0 == 0.0f || e1 == 0.0f || e2 == 0.0f ||
        !(std::abs(sum) >= std::numeric_limits<float>::min())) {
        const float x[3] = {ax, bx, cx}, y[3] = {ay, by, cy}, z[3] = {az, bz, cz};
        return hit_from_exact_edges(x, y, z, t_plane, t_min, t_max);
    }
    const float inv = 1.0f / sum;
    const float t_bary = ((e0 * az + e1 * bz) + e2 * cz) * inv;
    const float z_lo = std::min(std::min(az, bz), cz), z_hi = std::max(std::max(az, bz), cz);
    const float t = t_plane >= z_lo && t_plane <= z_hi ? t_plane : t_bary;
    if (!(past_start(t, t_min) && t <= t_max)) return std::nullopt;
    return TriangleHit{t, e1 * inv, e2 * inv};
}

}  // namespace glint
