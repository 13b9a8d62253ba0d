#pragma once

// The SIMD kernels of WideBvh: the slab test of eight boxes, and intersect() of
// geometry/triangle.cpp on a packet of four triangles or two packets of eight. Internal to
// wide_bvh.cpp and its micro-benchmarks; every kernel gives the same bits as the scalar code it
// mirrors.

#include <immintrin.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "accel/simd_lanes.h"
#include "accel/wide_bvh.h"
#include "geometry/aabb.h"

namespace glint::wide {

/// Per-ray constants of the triangle test, broadcast to the lanes of V (F4 or F8).
template <class V>
struct RayLanes {
    V origin[3], dir[3];
    V origin_x, origin_y, origin_z;  ///< origin[kx], origin[ky], origin[kz].
    V shear_x, shear_y, shear_z;
    int kx, ky, kz;
};

/// Per-ray constants broadcast to SSE lanes.
struct SimdRay {
    RayLanes<F4> tri;
    F4 inv_dir[3];
    /// The fused slab test's offsets (FusedSlabRay), when `fused`.
    F4 entry_offset[3], exit_offset[3];
    bool fused;
    /// Per axis, the byte offset in a node of the bounds the ray crosses first (near) and last
    /// (far): the low ones when the direction is positive (+0 included), else the high ones.
    int near[3], far[3];
};

/// The SIMD form of a ray, from its frame (make_ray_frame) and inverse_direction().
inline SimdRay make_simd_ray(const Ray& ray, const RayFrame& frame, const glm::vec3& inv_dir) {
    SimdRay r;
    RayLanes<F4>& t = r.tri;
    const std::optional<FusedSlabRay> fused =
        fused_slab_tests ? fused_slab_ray(ray.origin, inv_dir) : std::nullopt;
    r.fused = fused.has_value();
    for (int a = 0; a < 3; ++a) {
        r.entry_offset[a] = F4::all(fused ? fused->entry_offset[a] : 0.0f);
        r.exit_offset[a] = F4::all(fused ? fused->exit_offset[a] : 0.0f);
        t.origin[a] = F4::all(ray.origin[a]);
        t.dir[a] = F4::all(ray.dir[a]);
        r.inv_dir[a] = F4::all(inv_dir[a]);
        const int lo = int(offsetof(WideBvh::Node, lo) + sizeof(float) * WideBvh::width * a);
        const int hi = int(offsetof(WideBvh::Node, hi) + sizeof(float) * WideBvh::width * a);
        const bool negative = std::signbit(inv_dir[a]);
        r.near[a] = negative ? hi : lo;
        r.far[a] = negative ? lo : hi;
    }
    t.origin_x = t.origin[frame.kx];
    t.origin_y = t.origin[frame.ky];
    t.origin_z = t.origin[frame.kz];
    t.shear_x = F4::all(frame.shear_x);
    t.shear_y = F4::all(frame.shear_y);
    t.shear_z = F4::all(frame.shear_z);
    t.kx = frame.kx, t.ky = frame.ky, t.kz = frame.kz;
    return r;
}

/// The bounds at byte offset `offset` of a node, from lane `first`.
inline const float* node_plane(const WideBvh::Node& node, int offset, int first = 0) {
    return reinterpret_cast<const float*>(reinterpret_cast<const char*>(&node) + offset) + first;
}

/// The slab test of geometry/aabb.h for the V::lanes boxes of the node from lane `first`, with
/// each axis's near and far planes chosen once per ray by the direction's sign instead of
/// sorted per box by min and max: for a positive direction (lo - o) * inv <= (hi - o) * inv
/// whenever neither is NaN, so the distances are the same. A NaN distance (a ray in a slab's
/// plane, 0 * inf) is ignored: min and max return their second operand when either is NaN, and
/// the running bounds are always the second operand. Returns the entry distances and sets
/// `mask` to the boxes entered.
template <class V, class Ray>
inline V slab_lanes(const WideBvh::Node& node, int first, const Ray& r, V t_min, V t_max,
                    int& mask) {
    const V widen = V::all(slab_exit_widening);
    V lo_t = t_min, hi_t = t_max;
    for (int a = 0; a < 3; ++a) {
        const V near_t =
            (V::load(node_plane(node, r.near[a], first)) - r.tri.origin[a]) * r.inv_dir[a];
        const V far_t =
            (V::load(node_plane(node, r.far[a], first)) - r.tri.origin[a]) * r.inv_dir[a];
        lo_t = max(near_t, lo_t);
        hi_t = min(far_t * widen, hi_t);
    }
    mask = bits(lo_t <= hi_t);
    return lo_t;
}

#ifdef __FMA__
/// fused_slab_entry of geometry/aabb.h, the same operations lane for lane, for a ray whose
/// `fused` is set: one FMA per plane, no NaN, the nearest exit widened once.
template <class V, class Ray>
inline V fused_slab_lanes(const WideBvh::Node& node, int first, const Ray& r, V t_min, V t_max,
                          int& mask) {
    V near_t[3], far_t[3];
    for (int a = 0; a < 3; ++a) {
        near_t[a] =
            fmsub(V::load(node_plane(node, r.near[a], first)), r.inv_dir[a], r.entry_offset[a]);
        far_t[a] =
            fmsub(V::load(node_plane(node, r.far[a], first)), r.inv_dir[a], r.exit_offset[a]);
    }
    const V lo_t = max(max(near_t[0], near_t[1]), max(near_t[2], t_min));
    const V exit_t = min(min(far_t[0], far_t[1]), far_t[2]) * V::all(slab_exit_widening);
    mask = bits(lo_t <= min(exit_t, t_max));
    return lo_t;
}
#endif

/// The slab test in the ray's form, fused or not.
template <class V, class Ray>
[[gnu::always_inline]] inline V ray_slab_lanes(const WideBvh::Node& node, int first, const Ray& r,
                                               V t_min, V t_max, int& mask) {
#ifdef __FMA__
    if (r.fused) return fused_slab_lanes(node, first, r, t_min, t_max, mask);
#endif
    return slab_lanes(node, first, r, t_min, t_max, mask);
}

/// All eight boxes with SSE: two halves. Returns the bit mask of boxes entered and stores the
/// entry distances; t_max is the cull distance (slab_cull_distance).
inline int slab8_sse(const WideBvh::Node& node, const SimdRay& r, float t_min, float t_max,
                     float* enter) {
    const F4 lo = F4::all(t_min), hi = F4::all(t_max);
    int m0, m1;
    store(enter, ray_slab_lanes(node, 0, r, lo, hi, m0));
    store(enter + 4, ray_slab_lanes(node, 4, r, lo, hi, m1));
    return m0 | m1 << 4;
}

#ifdef __AVX2__
#ifndef __FMA__
#error "The AVX2 node test needs FMA: build with -mfma (every AVX2 CPU has it)"
#endif
/// Per-ray constants broadcast to AVX lanes: the node test's, and the triangle test's for
/// leaves of two packets.
struct SimdRay8 {
    RayLanes<F8> tri;
    F8 inv_dir[3];
    F8 entry_offset[3], exit_offset[3];
    bool fused;
    int near[3], far[3];
};

inline SimdRay8 widen_ray(const SimdRay& r) {
    SimdRay8 w;
    auto wide = [](F4 x) { return F8::join(x, x); };
    const RayLanes<F4>& t = r.tri;
    w.fused = r.fused;
    for (int a = 0; a < 3; ++a) {
        w.inv_dir[a] = wide(r.inv_dir[a]);
        w.entry_offset[a] = wide(r.entry_offset[a]);
        w.exit_offset[a] = wide(r.exit_offset[a]);
        w.near[a] = r.near[a];
        w.far[a] = r.far[a];
        w.tri.origin[a] = wide(t.origin[a]);
        w.tri.dir[a] = wide(t.dir[a]);
    }
    w.tri.origin_x = wide(t.origin_x);
    w.tri.origin_y = wide(t.origin_y);
    w.tri.origin_z = wide(t.origin_z);
    w.tri.shear_x = wide(t.shear_x);
    w.tri.shear_y = wide(t.shear_y);
    w.tri.shear_z = wide(t.shear_z);
    w.tri.kx = t.kx, w.tri.ky = t.ky, w.tri.kz = t.kz;
    return w;
}

/// slab8_sse in one AVX register: the same operations lane for lane.
inline int slab8_avx2(const WideBvh::Node& node, const SimdRay8& r, float t_min, float t_max,
                      float* enter) {
    int mask;
    store(enter, ray_slab_lanes(node, 0, r, F8::all(t_min), F8::all(t_max), mask));
    return mask;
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

/// Corner c's coordinate a in the lanes of V: one packet's four, or two consecutive packets'
/// eight.
inline F4 corner_lanes(const WideBvh::Packet* pk, int c, int a, F4) {
    return {_mm_load_ps(pk->p[c][a])};
}
/// The lanes' normals, rounded from double as prepare() rounds them.
inline void normal_lanes(const WideBvh::Packet* pk, F4 n[3]) {
    __m128 m[3];
    normal4(*pk, m);
    for (int a = 0; a < 3; ++a) n[a] = {m[a]};
}
#ifdef __AVX__
inline F8 corner_lanes(const WideBvh::Packet* pk, int c, int a, F8) {
    return F8::join(corner_lanes(pk, c, a, F4{}), corner_lanes(pk + 1, c, a, F4{}));
}
inline void normal_lanes(const WideBvh::Packet* pk, F8 n[3]) {
    F4 lo[3], hi[3];
    normal_lanes(pk, lo);
    normal_lanes(pk + 1, hi);
    for (int a = 0; a < 3; ++a) n[a] = F8::join(lo[a], hi[a]);
}
#endif

/// past_start() of geometry/triangle.h, lane by lane.
template <class V>
inline V past_start(V t, V t_min) {
    return (t > t_min) | andnot(t_min == V::all(0.0f), t == t_min);
}

/// intersect() of geometry/triangle.cpp on the triangles of one packet (V = F4) or of two
/// consecutive packets (V = F8): the same operations in the same order, so each lane's result
/// equals the scalar one bit for bit. Returns the lanes that hit, with their t, u, v.
template <class V>
[[gnu::always_inline]] inline int intersect_lanes(const WideBvh::Packet* pk, const RayLanes<V>& r,
                                                  V t_min, V t_max, V& t_out, V& u_out, V& v_out) {
    // The corners relative to the origin, loaded in the ray's axis order (indexing memory by
    // kx, ky, kz rather than registers keeps them out of the stack).
    V x[3], y[3], z[3];
    for (int c = 0; c < 3; ++c) {
        const V rx = corner_lanes(pk, c, r.kx, V{}) - r.origin_x;
        const V ry = corner_lanes(pk, c, r.ky, V{}) - r.origin_y;
        z[c] = corner_lanes(pk, c, r.kz, V{}) - r.origin_z;
        x[c] = rx + r.shear_x * z[c];
        y[c] = ry + r.shear_y * z[c];
    }
    const V e0 = x[1] * y[2] - y[1] * x[2];
    const V e1 = x[2] * y[0] - y[2] * x[0];
    const V e2 = x[0] * y[1] - y[0] * x[1];
    // All three e >= 0 or all <= 0, by their minimum and maximum; min and max may drop a NaN
    // e, but then the sum is NaN and its ordered test against zero rejects the lane, as the
    // scalar code rejects it.
    const V zero = V::all(0.0f);
    const V pos = min(min(e0, e1), e2) >= zero;
    const V neg = max(max(e0, e1), e2) <= zero;
    const V sum = (e0 + e1) + e2;
    V mask = (pos | neg) & nonzero(sum);
    if (bits(mask) == 0) return 0;

    V n[3], rel0[3];
    normal_lanes(pk, n);
    for (int a = 0; a < 3; ++a) rel0[a] = corner_lanes(pk, 0, a, V{}) - r.origin[a];
    auto dot = [](const V a[3], const V b[3]) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; };
    // The two forms of t and the choice between them, as in the scalar code.
    const V z0 = r.shear_z * z[0];
    const V z1 = r.shear_z * z[1];
    const V z2 = r.shear_z * z[2];
    const V inv = V::all(1.0f) / sum;
    const V t_bary = ((e0 * z0 + e1 * z1) + e2 * z2) * inv;
    const V t_plane = dot(rel0, n) / dot(r.dir, n);
    const V z_lo = min(min(z0, z1), z2);
    const V z_hi = max(max(z0, z1), z2);
    const V t = select((t_plane >= z_lo) & (t_plane <= z_hi), t_plane, t_bary);
    mask = mask & past_start(t, t_min) & (t <= t_max);
    t_out = t;
    u_out = e1 * inv;
    v_out = e2 * inv;
    return bits(mask);
}

/// intersect_lanes() on one packet, in raw SSE registers.
inline int intersect4(const WideBvh::Packet& pk, const SimdRay& r, __m128 t_min, __m128 t_max,
                      __m128& t_out, __m128& u_out, __m128& v_out) {
    F4 t{}, u{}, v{};
    const int hits = intersect_lanes(&pk, r.tri, F4{t_min}, F4{t_max}, t, u, v);
    t_out = t.v, u_out = u.v, v_out = v.v;
    return hits;
}

}  // namespace glint::wide
