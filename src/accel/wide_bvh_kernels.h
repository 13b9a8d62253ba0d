#pragma once

// The SIMD kernels of WideBvh: the slab test of eight boxes, and intersect() of
// geometry/triangle.cpp on a packet of four triangles. Internal to wide_bvh.cpp and its
// micro-benchmarks; every kernel gives the same bits as the scalar code it mirrors.

#include <immintrin.h>

#include <cmath>
#include <cstddef>
#include <limits>

#include "accel/wide_bvh.h"

namespace glint::wide {

/// Per-ray constants broadcast to SSE lanes.
struct SimdRay {
    __m128 origin[3], inv_dir[3], dir[3];
    __m128 origin_x, origin_y, origin_z;  ///< origin[kx], origin[ky], origin[kz].
    __m128 shear_x, shear_y, shear_z;
    int kx, ky, kz;
    /// Per axis, the byte offset in a node of the bounds the ray crosses first (near) and last
    /// (far): the low ones when the direction is positive (+0 included), else the high ones.
    int near[3], far[3];
};

/// The SIMD form of a ray, from its frame (make_ray_frame) and inverse_direction().
inline SimdRay make_simd_ray(const Ray& ray, const RayFrame& frame, const glm::vec3& inv_dir) {
    SimdRay r;
    for (int a = 0; a < 3; ++a) {
        r.origin[a] = _mm_set1_ps(ray.origin[a]);
        r.inv_dir[a] = _mm_set1_ps(inv_dir[a]);
        r.dir[a] = _mm_set1_ps(ray.dir[a]);
        const int lo = int(offsetof(WideBvh::Node, lo) + sizeof(float) * WideBvh::width * a);
        const int hi = int(offsetof(WideBvh::Node, hi) + sizeof(float) * WideBvh::width * a);
        const bool negative = std::signbit(inv_dir[a]);
        r.near[a] = negative ? hi : lo;
        r.far[a] = negative ? lo : hi;
    }
    r.origin_x = r.origin[frame.kx];
    r.origin_y = r.origin[frame.ky];
    r.origin_z = r.origin[frame.kz];
    r.shear_x = _mm_set1_ps(frame.shear_x);
    r.shear_y = _mm_set1_ps(frame.shear_y);
    r.shear_z = _mm_set1_ps(frame.shear_z);
    r.kx = frame.kx, r.ky = frame.ky, r.kz = frame.kz;
    return r;
}

/// The bounds at byte offset `offset` of a node, from lane `first`.
inline const float* node_plane(const WideBvh::Node& node, int offset, int first = 0) {
    return reinterpret_cast<const float*>(reinterpret_cast<const char*>(&node) + offset) + first;
}

// The slab test of geometry/aabb.h, with each axis's near and far planes chosen once per ray
// by the direction's sign instead of sorted per box by min and max: for a positive direction
// (lo - o) * inv <= (hi - o) * inv whenever neither is NaN, so the distances are the same. A
// NaN distance (a ray in a slab's plane, 0 * inf) is ignored: SSE min/max return their second
// operand when either is NaN, and the running bounds are always the second operand.

/// The slab test for four boxes starting at lane `first` of the node.
inline __m128 slab4(const WideBvh::Node& node, int first, const SimdRay& r, __m128 t_min,
                    __m128 t_max, int& mask) {
    const __m128 widen = _mm_set1_ps(1.0f + 2.0f * 3.0f * std::numeric_limits<float>::epsilon());
    __m128 lo_t = t_min, hi_t = t_max;
    for (int a = 0; a < 3; ++a) {
        const __m128 near = _mm_mul_ps(
            _mm_sub_ps(_mm_load_ps(node_plane(node, r.near[a], first)), r.origin[a]), r.inv_dir[a]);
        const __m128 far = _mm_mul_ps(
            _mm_sub_ps(_mm_load_ps(node_plane(node, r.far[a], first)), r.origin[a]), r.inv_dir[a]);
        lo_t = _mm_max_ps(near, lo_t);
        hi_t = _mm_min_ps(_mm_mul_ps(far, widen), hi_t);
    }
    mask = _mm_movemask_ps(_mm_cmple_ps(lo_t, hi_t));
    return lo_t;
}

/// All eight boxes with SSE: two halves. Returns the bit mask of boxes entered and stores the
/// entry distances.
inline int slab8_sse(const WideBvh::Node& node, const SimdRay& r, float t_min, float t_max,
                     float* enter) {
    const __m128 lo = _mm_set1_ps(t_min), hi = _mm_set1_ps(t_max);
    int m0, m1;
    _mm_store_ps(enter, slab4(node, 0, r, lo, hi, m0));
    _mm_store_ps(enter + 4, slab4(node, 4, r, lo, hi, m1));
    return m0 | m1 << 4;
}

#ifdef __AVX2__
/// Per-ray constants broadcast to AVX lanes, for the node test.
struct SimdRay8 {
    __m256 origin[3], inv_dir[3];
    int near[3], far[3];
};

inline SimdRay8 widen_ray(const SimdRay& r) {
    SimdRay8 w;
    for (int a = 0; a < 3; ++a) {
        w.origin[a] = _mm256_set_m128(r.origin[a], r.origin[a]);
        w.inv_dir[a] = _mm256_set_m128(r.inv_dir[a], r.inv_dir[a]);
        w.near[a] = r.near[a];
        w.far[a] = r.far[a];
    }
    return w;
}

/// slab8_sse in one AVX register: the same operations lane for lane (min/max keep SSE's
/// second-operand rule for NaN).
inline int slab8_avx2(const WideBvh::Node& node, const SimdRay8& r, float t_min, float t_max,
                      float* enter) {
    const __m256 widen = _mm256_set1_ps(1.0f + 2.0f * 3.0f * std::numeric_limits<float>::epsilon());
    __m256 lo_t = _mm256_set1_ps(t_min), hi_t = _mm256_set1_ps(t_max);
    for (int a = 0; a < 3; ++a) {
        const __m256 near = _mm256_mul_ps(
            _mm256_sub_ps(_mm256_load_ps(node_plane(node, r.near[a])), r.origin[a]), r.inv_dir[a]);
        const __m256 far = _mm256_mul_ps(
            _mm256_sub_ps(_mm256_load_ps(node_plane(node, r.far[a])), r.origin[a]), r.inv_dir[a]);
        lo_t = _mm256_max_ps(near, lo_t);
        hi_t = _mm256_min_ps(_mm256_mul_ps(far, widen), hi_t);
    }
    _mm256_store_ps(enter, lo_t);
    return _mm256_movemask_ps(_mm256_cmp_ps(lo_t, hi_t, _CMP_LE_OQ));
}
#endif

/// prepare()'s normal (p1 - p0) x (p2 - p0) for four lanes: the same double-precision
/// operations (all four lanes in one AVX register, or two per SSE register), rounded once to
/// float.
inline void normal4(const WideBvh::Packet& pk, __m128 n[3]) {
#ifdef __AVX__
    __m256d p[3][3];  // [corner][axis].
    for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a) p[c][a] = _mm256_cvtps_pd(_mm_load_ps(pk.p[c][a]));
    __m256d x[3], y[3];
    for (int a = 0; a < 3; ++a) {
        x[a] = _mm256_sub_pd(p[1][a], p[0][a]);
        y[a] = _mm256_sub_pd(p[2][a], p[0][a]);
    }
    // glm::cross: (x.y y.z - y.y x.z, x.z y.x - y.z x.x, x.x y.y - y.x x.y).
    n[0] = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_mul_pd(x[1], y[2]), _mm256_mul_pd(y[1], x[2])));
    n[1] = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_mul_pd(x[2], y[0]), _mm256_mul_pd(y[2], x[0])));
    n[2] = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_mul_pd(x[0], y[1]), _mm256_mul_pd(y[0], x[1])));
#else
    __m128d lo[3][3], hi[3][3];  // [corner][axis], lanes 0-1 and 2-3.
    for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a) {
            const __m128 v = _mm_load_ps(pk.p[c][a]);
            lo[c][a] = _mm_cvtps_pd(v);
            hi[c][a] = _mm_cvtps_pd(_mm_movehl_ps(v, v));
        }
    auto cross = [](__m128d(*p)[3], __m128d out[3]) {
        __m128d x[3], y[3];
        for (int a = 0; a < 3; ++a) {
            x[a] = _mm_sub_pd(p[1][a], p[0][a]);
            y[a] = _mm_sub_pd(p[2][a], p[0][a]);
        }
        out[0] = _mm_sub_pd(_mm_mul_pd(x[1], y[2]), _mm_mul_pd(y[1], x[2]));
        out[1] = _mm_sub_pd(_mm_mul_pd(x[2], y[0]), _mm_mul_pd(y[2], x[0]));
        out[2] = _mm_sub_pd(_mm_mul_pd(x[0], y[1]), _mm_mul_pd(y[0], x[1]));
    };
    __m128d nl[3], nh[3];
    cross(lo, nl);
    cross(hi, nh);
    for (int a = 0; a < 3; ++a) n[a] = _mm_movelh_ps(_mm_cvtpd_ps(nl[a]), _mm_cvtpd_ps(nh[a]));
#endif
}

/// intersect() of geometry/triangle.cpp on four triangles: the same operations in the same
/// order, so each lane's result equals the scalar one bit for bit. Returns the lanes that hit,
/// with their t, u, v.
inline int intersect4(const WideBvh::Packet& pk, const SimdRay& r, __m128 t_min, __m128 t_max,
                      __m128& t_out, __m128& u_out, __m128& v_out) {
    // The corners relative to the origin, loaded in the ray's axis order (indexing memory by
    // kx, ky, kz rather than registers keeps them out of the stack).
    __m128 x[3], y[3], z[3];
    for (int c = 0; c < 3; ++c) {
        const __m128 rx = _mm_sub_ps(_mm_load_ps(pk.p[c][r.kx]), r.origin_x);
        const __m128 ry = _mm_sub_ps(_mm_load_ps(pk.p[c][r.ky]), r.origin_y);
        z[c] = _mm_sub_ps(_mm_load_ps(pk.p[c][r.kz]), r.origin_z);
        x[c] = _mm_add_ps(rx, _mm_mul_ps(r.shear_x, z[c]));
        y[c] = _mm_add_ps(ry, _mm_mul_ps(r.shear_y, z[c]));
    }
    const __m128 e0 = _mm_sub_ps(_mm_mul_ps(x[1], y[2]), _mm_mul_ps(y[1], x[2]));
    const __m128 e1 = _mm_sub_ps(_mm_mul_ps(x[2], y[0]), _mm_mul_ps(y[2], x[0]));
    const __m128 e2 = _mm_sub_ps(_mm_mul_ps(x[0], y[1]), _mm_mul_ps(y[0], x[1]));
    // All three e >= 0 or all <= 0, by their minimum and maximum; min and max may drop a NaN
    // e, but then the sum is NaN and its ordered test against zero rejects the lane, as the
    // scalar code rejects it.
    const __m128 zero = _mm_setzero_ps();
    const __m128 pos = _mm_cmpge_ps(_mm_min_ps(_mm_min_ps(e0, e1), e2), zero);
    const __m128 neg = _mm_cmple_ps(_mm_max_ps(_mm_max_ps(e0, e1), e2), zero);
    const __m128 sum = _mm_add_ps(_mm_add_ps(e0, e1), e2);
#ifdef __AVX__
    const __m128 nonzero = _mm_cmp_ps(sum, zero, _CMP_NEQ_OQ);
#else
    const __m128 nonzero = _mm_or_ps(_mm_cmplt_ps(sum, zero), _mm_cmpgt_ps(sum, zero));
#endif
    __m128 mask = _mm_and_ps(_mm_or_ps(pos, neg), nonzero);
    if (_mm_movemask_ps(mask) == 0) return 0;

    __m128 n[3], rel0[3];
    normal4(pk, n);
    for (int a = 0; a < 3; ++a) rel0[a] = _mm_sub_ps(_mm_load_ps(pk.p[0][a]), r.origin[a]);
    auto dot = [](const __m128 a[3], const __m128 b[3]) {
        return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a[0], b[0]), _mm_mul_ps(a[1], b[1])),
                          _mm_mul_ps(a[2], b[2]));
    };
    // The two forms of t and the choice between them, as in the scalar code.
    const __m128 z0 = _mm_mul_ps(r.shear_z, z[0]);
    const __m128 z1 = _mm_mul_ps(r.shear_z, z[1]);
    const __m128 z2 = _mm_mul_ps(r.shear_z, z[2]);
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), sum);
    const __m128 t_bary = _mm_mul_ps(
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(e0, z0), _mm_mul_ps(e1, z1)), _mm_mul_ps(e2, z2)), inv);
    const __m128 t_plane = _mm_div_ps(dot(rel0, n), dot(r.dir, n));
    const __m128 z_lo = _mm_min_ps(_mm_min_ps(z0, z1), z2);
    const __m128 z_hi = _mm_max_ps(_mm_max_ps(z0, z1), z2);
    const __m128 plane_ok = _mm_and_ps(_mm_cmpge_ps(t_plane, z_lo), _mm_cmple_ps(t_plane, z_hi));
    const __m128 t = _mm_or_ps(_mm_and_ps(plane_ok, t_plane), _mm_andnot_ps(plane_ok, t_bary));
    mask = _mm_and_ps(mask, _mm_and_ps(_mm_cmpge_ps(t, t_min), _mm_cmple_ps(t, t_max)));
    t_out = t;
    u_out = _mm_mul_ps(e1, inv);
    v_out = _mm_mul_ps(e2, inv);
    return _mm_movemask_ps(mask);
}

}  // namespace glint::wide
