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
#include "geometry/triangle.h"

namespace glint::wide {

/// Per-ray constants of the triangle test. They are kept as scalars and broadcast where a
/// kernel uses them (a broadcast from memory costs what a vector load does), so that one ray
/// serves kernels of every width and setting a ray up stores 20 floats, not 20 vectors.
struct TriangleRay {
    float origin[3], dir[3];
    float origin_x, origin_y, origin_z;  ///< origin[kx], origin[ky], origin[kz].
    float shear_x, shear_y, shear_z;
    int kx, ky, kz;
    uint32_t skip_prim;  ///< Ray::skip_prim.
};

/// Per-ray constants of the node and triangle tests.
struct SimdRay {
    TriangleRay tri;
    float inv_dir[3];
    /// The fused slab test's offsets (FusedSlabRay), when `fused`.
    float entry_offset[3], exit_offset[3];
    bool fused;
    /// Per axis, the byte offset in a node of the bounds the ray crosses first (near) and last
    /// (far): the low ones when the direction is positive (+0 included), else the high ones.
    /// Pointer-sized, so that a load addresses node + offset without a sign extension and add.
    std::ptrdiff_t near[3], far[3];
};

/// The SIMD form of a ray, from the scalar code's per-ray set-up (make_ray_frame(),
/// inverse_direction(), fused_slab_ray()), which is a large part of the cost of a ray that
/// misses early.
inline SimdRay make_simd_ray(const Ray& ray) {
    SimdRay r;
    TriangleRay& t = r.tri;
    const RayFrame frame = make_ray_frame(ray);
    t.kx = frame.kx, t.ky = frame.ky, t.kz = frame.kz;
    t.skip_prim = ray.skip_prim;
    t.shear_x = frame.shear_x, t.shear_y = frame.shear_y, t.shear_z = frame.shear_z;
    t.origin_x = ray.origin[t.kx];
    t.origin_y = ray.origin[t.ky];
    t.origin_z = ray.origin[t.kz];
    // inverse_direction() and fused_slab_ray(), kept in SSE lanes rather than unpacked.
    const __m128 inv = inverse_direction(_mm_setr_ps(ray.dir.x, ray.dir.y, ray.dir.z, 1.0f));
    __m128 down, up;
    const int finite = fused_slab_offsets(
        _mm_setr_ps(ray.origin.x, ray.origin.y, ray.origin.z, 0.0f), inv, down, up);
    r.fused = fused_slab_tests && (finite & 7) == 7;
    alignas(16) float inv_f[4], down_f[4], up_f[4];
    _mm_store_ps(inv_f, inv);
    _mm_store_ps(down_f, down);
    _mm_store_ps(up_f, up);
    const int negative = _mm_movemask_ps(inv);
    for (int k = 0; k < 3; ++k) {
        t.origin[k] = ray.origin[k];
        t.dir[k] = ray.dir[k];
        r.inv_dir[k] = inv_f[k];
        r.entry_offset[k] = up_f[k];
        r.exit_offset[k] = down_f[k];
        const std::ptrdiff_t lo = offsetof(WideBvh::Node, lo) + sizeof(float) * WideBvh::width * k;
        const std::ptrdiff_t hi = offsetof(WideBvh::Node, hi) + sizeof(float) * WideBvh::width * k;
        r.near[k] = negative >> k & 1 ? hi : lo;
        r.far[k] = negative >> k & 1 ? lo : hi;
    }
    return r;
}

/// The bounds at byte offset `offset` of a node, from lane `first`.
inline const float* node_plane(const WideBvh::Node& node, std::ptrdiff_t offset, int first = 0) {
    return reinterpret_cast<const float*>(reinterpret_cast<const char*>(&node) + offset) + first;
}

/// The slab test of geometry/aabb.h for the V::lanes boxes of the node from lane `first`, with
/// each axis's near and far planes chosen once per ray by the direction's sign instead of
/// sorted per box by min and max: for a positive direction (lo - o) * inv <= (hi - o) * inv
/// whenever neither is NaN, so the distances are the same. A NaN distance (a ray in a slab's
/// plane, 0 * inf) is ignored: min and max return their second operand when either is NaN, and
/// the running bounds are always the second operand. Returns the entry distances and sets
/// `mask` to the boxes entered.
template <class V>
inline V slab_lanes(const WideBvh::Node& node, int first, const SimdRay& r, V t_min, V t_max,
                    int& mask) {
    const V widen = V::all(slab_exit_widening);
    V lo_t = t_min, hi_t = t_max;
    for (int a = 0; a < 3; ++a) {
        const V origin = V::all(r.tri.origin[a]), inv = V::all(r.inv_dir[a]);
        const V near_t = (V::load(node_plane(node, r.near[a], first)) - origin) * inv;
        const V far_t = (V::load(node_plane(node, r.far[a], first)) - origin) * inv;
        lo_t = max(near_t, lo_t);
        hi_t = min(far_t * widen, hi_t);
    }
    mask = bits(lo_t <= hi_t);
    return lo_t;
}

#ifdef __FMA__
/// fused_slab_entry of geometry/aabb.h, the same operations lane for lane, for a ray whose
/// `fused` is set: one FMA per plane, no NaN, the nearest exit widened once.
template <class V>
inline V fused_slab_lanes(const WideBvh::Node& node, int first, const SimdRay& r, V t_min, V t_max,
                          int& mask) {
    V near_t[3], far_t[3];
    for (int a = 0; a < 3; ++a) {
        const V inv = V::all(r.inv_dir[a]);
        near_t[a] =
            fmsub(V::load(node_plane(node, r.near[a], first)), inv, V::all(r.entry_offset[a]));
        far_t[a] = fmsub(V::load(node_plane(node, r.far[a], first)), inv, V::all(r.exit_offset[a]));
    }
    const V lo_t = max(max(near_t[0], near_t[1]), max(near_t[2], t_min));
    const V exit_t = min(min(far_t[0], far_t[1]), far_t[2]) * V::all(slab_exit_widening);
    mask = bits(lo_t <= min(exit_t, t_max));
    return lo_t;
}
#endif

/// The slab test in the ray's form, fused or not.
template <class V>
[[gnu::always_inline]] inline V ray_slab_lanes(const WideBvh::Node& node, int first,
                                               const SimdRay& r, V t_min, V t_max, int& mask) {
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
/// slab8_sse in one AVX register: the same operations lane for lane.
inline int slab8_avx2(const WideBvh::Node& node, const SimdRay& r, float t_min, float t_max,
                      float* enter) {
    int mask;
    store(enter, ray_slab_lanes(node, 0, r, F8::all(t_min), F8::all(t_max), mask));
    return mask;
}
#endif

/// Corner c's coordinate a in the lanes of V: one packet's four, or two consecutive packets'
/// eight.
inline F4 corner_lanes(const WideBvh::Packet* pk, int c, int a, F4) {
    return {_mm_load_ps(pk->p[c][a])};
}
/// The lanes' normals, prepare()'s.
inline void normal_lanes(const WideBvh::Packet* pk, F4 n[3]) {
    for (int a = 0; a < 3; ++a) n[a] = {_mm_load_ps(pk->n[a])};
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

/// The lanes of one packet (F4) or two (F8) that hold triangle `prim`.
inline int prim_lanes(const WideBvh::Packet* pk, uint32_t prim, F4) {
    const __m128i ids = _mm_load_si128(reinterpret_cast<const __m128i*>(pk->prim));
    return _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ids, _mm_set1_epi32(int(prim)))));
}
#ifdef __AVX__
inline int prim_lanes(const WideBvh::Packet* pk, uint32_t prim, F8) {
    return prim_lanes(pk, prim, F4{}) | prim_lanes(pk + 1, prim, F4{}) << 4;
}
#endif

/// past_start() of geometry/triangle.h, lane by lane.
template <class V>
inline V past_start(V t, V t_min) {
    return (t > t_min) | andnot(t_min == V::all(0.0f), t == t_min);
}

/// intersect() of geometry/triangle.cpp on the triangles of one packet (V = F4) or of two
/// consecutive packets (V = F8), those of `lanes` only: the same operations in the same order,
/// so each lane's result equals the scalar one bit for bit. The ray's skip_prim is no hit: it is
/// masked off once the edges are tested, where few lanes are left. Returns the lanes that hit,
/// with their t, u, v.
template <class V>
[[gnu::always_inline]] inline int intersect_lanes(const WideBvh::Packet* pk, const TriangleRay& r,
                                                  int lanes, float t_min, float t_max, V& t_out,
                                                  V& u_out, V& v_out) {
    // The corners relative to the origin, loaded in the ray's axis order (indexing memory by
    // kx, ky, kz rather than registers keeps them out of the stack).
    const V origin_x = V::all(r.origin_x), origin_y = V::all(r.origin_y),
            origin_z = V::all(r.origin_z);
    const V shear_x = V::all(r.shear_x), shear_y = V::all(r.shear_y);
    V x[3], y[3], z[3];
    for (int c = 0; c < 3; ++c) {
        const V rx = corner_lanes(pk, c, r.kx, V{}) - origin_x;
        const V ry = corner_lanes(pk, c, r.ky, V{}) - origin_y;
        z[c] = corner_lanes(pk, c, r.kz, V{}) - origin_z;
        x[c] = rx + shear_x * z[c];
        y[c] = ry + shear_y * z[c];
    }
    const V e0 = x[1] * y[2] - y[1] * x[2];
    const V e1 = x[2] * y[0] - y[2] * x[0];
    const V e2 = x[0] * y[1] - y[0] * x[1];
    // All three e >= 0 or all <= 0, by their minimum and maximum; min and max may drop a NaN
    // e, but then the sum is NaN and its ordered test against zero rejects the lane, as the
    // scalar code rejects it.
    const V zero = V::all(0.0f);
    const V e_min = min(min(e0, e1), e2), e_max = max(max(e0, e1), e2);
    int inside = lanes & bits((e_min >= zero) | (e_max <= zero));
    if (inside == 0) return 0;
    inside &= ~prim_lanes(pk, r.skip_prim, V{});
    if (inside == 0) return 0;
    // Choice 4's lanes, left to hit_from_exact_edges(): an e of 0 in a lane inside is its
    // minimum or its maximum; a sum below the smallest normal float, or NaN, goes there too.
    const V sum = (e0 + e1) + e2;
    const int exact =
        inside & bits(((e_min == zero) | (e_max == zero)) |
                      below_or_nan(abs(sum), V::all(std::numeric_limits<float>::min())));

    V n[3], rel0[3], dir[3];
    normal_lanes(pk, n);
    for (int a = 0; a < 3; ++a) {
        rel0[a] = corner_lanes(pk, 0, a, V{}) - V::all(r.origin[a]);
        dir[a] = V::all(r.dir[a]);
    }
    auto dot = [](const V a[3], const V b[3]) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; };
    // The two forms of t and the choice between them, as in the scalar code.
    const V shear_z = V::all(r.shear_z);
    const V z0 = shear_z * z[0];
    const V z1 = shear_z * z[1];
    const V z2 = shear_z * z[2];
    const V inv = V::all(1.0f) / sum;
    const V t_bary = ((e0 * z0 + e1 * z1) + e2 * z2) * inv;
    const V t_plane = dot(rel0, n) / dot(dir, n);
    const V z_lo = min(min(z0, z1), z2);
    const V z_hi = max(max(z0, z1), z2);
    const V t = select((t_plane >= z_lo) & (t_plane <= z_hi), t_plane, t_bary);
    int hits = inside & ~exact & bits(past_start(t, V::all(t_min)) & (t <= V::all(t_max)));
    t_out = t;
    u_out = e1 * inv;
    v_out = e2 * inv;
    if (exact) [[unlikely]] {
        alignas(32) float xs[3][V::lanes], ys[3][V::lanes], zs[3][V::lanes], planes[V::lanes];
        alignas(32) float ts[V::lanes], us[V::lanes], vs[V::lanes];
        const V zv[3] = {z0, z1, z2};
        for (int c = 0; c < 3; ++c) {
            store(xs[c], x[c]);
            store(ys[c], y[c]);
            store(zs[c], zv[c]);
        }
        store(planes, t_plane);
        store(ts, t_out);
        store(us, u_out);
        store(vs, v_out);
        for (int lane = 0; lane < V::lanes; ++lane) {
            if (!(exact >> lane & 1)) continue;
            const float lx[3] = {xs[0][lane], xs[1][lane], xs[2][lane]};
            const float ly[3] = {ys[0][lane], ys[1][lane], ys[2][lane]};
            const float lz[3] = {zs[0][lane], zs[1][lane], zs[2][lane]};
            const auto h = hit_from_exact_edges(lx, ly, lz, planes[lane], t_min, t_max);
            if (!h) continue;
            hits |= 1 << lane;
            ts[lane] = h->t, us[lane] = h->u, vs[lane] = h->v;
        }
        t_out = V::load(ts);
        u_out = V::load(us);
        v_out = V::load(vs);
    }
    return hits;
}

}  // namespace glint::wide
