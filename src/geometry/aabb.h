#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <optional>
#include <utility>

namespace glint {

/// An axis-aligned box; the default box is empty (lo > hi) and grows by extend().
struct Aabb {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};

    void extend(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void extend(const Aabb& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
    glm::vec3 centre() const { return 0.5f * (lo + hi); }
    glm::vec3 diagonal() const { return hi - lo; }
    /// Surface area; 0 for an empty box so that it never wins an SAH comparison by accident.
    float half_area() const {
        if (empty()) return 0.0f;
        glm::vec3 d = diagonal();
        return d.x * d.y + d.y * d.z + d.z * d.x;
    }
    int largest_axis() const {
        glm::vec3 d = diagonal();
        return d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
    }
};

/// 1/d per component for the slab test. Zero components of either sign become +inf (adding
/// +0 turns -0 into +0), which the slab test below relies on for rays parallel to a slab.
inline __m128 inverse_direction(__m128 d) {
    return _mm_div_ps(_mm_set1_ps(1.0f), _mm_add_ps(d, _mm_setzero_ps()));
}
/// The same for a vector: one SSE division for the three components (each lane the IEEE
/// quotient a scalar division gives).
inline glm::vec3 inverse_direction(const glm::vec3& d) {
    alignas(16) float inv[4];
    _mm_store_ps(inv, inverse_direction(_mm_setr_ps(d.x, d.y, d.z, 1.0f)));
    return {inv[0], inv[1], inv[2]};
}

/// pbrt's robust bound, shared by every slab test: each exit distance is widened by 2 gamma(3)
/// so that rounding never culls a grazing hit.
inline constexpr float slab_exit_widening =
    1.0f + 2.0f * 3.0f * std::numeric_limits<float>::epsilon();

/// How far a box's computed entry distance may lie for the box still to hold a hit at t <= t_max.
/// An entry distance can come out above the true one by the rounding that slab_exit_widening
/// covers, so a box entered exactly where a hit lies (a triangle on the face it bounds) could
/// otherwise be culled against that hit's t; culling against t_max widened alike keeps every
/// slab test conservative. Which hit wins then depends on the tree only where the triangle
/// test's own t is off the true one by more than those 12 ulps (its barycentric form, on a
/// needle seen edge-on), not on the slab test's rounding.
inline float slab_cull_distance(float t_max) {
    return t_max >= 0.0f ? t_max * slab_exit_widening : t_max / slab_exit_widening;
}

/// The one slab test, in pbrt's form, with inv_dir from inverse_direction(). Returns the entry
/// distance, or +inf when the segment [t_min, t_max] misses the box (t_max widened by
/// slab_cull_distance).
/// A ray parallel to a slab whose origin lies exactly on one of its planes gives 0 * inf = NaN
/// for that plane; the comparisons are written so that a NaN bound is ignored, which makes the
/// slab inclusive (flat boxes of axis-aligned quads stay hittable by rays in their plane). A NaN
/// ray is therefore not rejected here: callers reject it once per ray.
inline float slab_entry(const Aabb& box, const glm::vec3& origin, const glm::vec3& inv_dir,
                        float t_min, float t_max) {
    float enter = t_min, exit = slab_cull_distance(t_max);
    for (int axis = 0; axis < 3; ++axis) {
        float near = (box.lo[axis] - origin[axis]) * inv_dir[axis];
        float far = (box.hi[axis] - origin[axis]) * inv_dir[axis];
        if (near > far) std::swap(near, far);
        far *= slab_exit_widening;
        enter = near > enter ? near : enter;
        exit = far < exit ? far : exit;
    }
    return enter <= exit ? enter : std::numeric_limits<float>::infinity();
}

/// x rounded outwards by at least the spacing of floats around it, either way, so that each
/// bound holds the exact value x is the rounding of: |x| * 2^-23 is at least that spacing (and
/// exact, a power-of-two scaling), and 2^-100 covers x near zero. That is a normal number, not
/// the smallest subnormal: a subnormal offset (a camera at x = 0) made every FMA meeting it take
/// a microcode assist, and primary rays 4x slower. Four lanes at once, each its own x.
inline void round_outwards(__m128 x, __m128& down, __m128& up) {
    const __m128 abs_x = _mm_andnot_ps(_mm_set1_ps(-0.0f), x);
    const __m128 step =
        _mm_add_ps(_mm_mul_ps(abs_x, _mm_set1_ps(std::numeric_limits<float>::epsilon())),
                   _mm_set1_ps(0x1p-100f));
    down = _mm_sub_ps(x, step);
    up = _mm_add_ps(x, step);
}

/// round_outwards of one value.
inline void round_outwards(float x, float& down, float& up) {
    __m128 d, u;
    round_outwards(_mm_set_ss(x), d, u);
    down = _mm_cvtss_f32(d);
    up = _mm_cvtss_f32(u);
}

/// The per-ray constants of the fused slab test: each plane's distance is bound * inv_dir -
/// origin * inv_dir, one FMA, with the product origin * inv_dir rounded up for entry planes and
/// down for exit planes. Exactly, bound * inv_dir - entry_offset <= (bound - origin) * inv_dir
/// <= bound * inv_dir - exit_offset, so a distance errs only by the rounding of inv_dir and of
/// the FMA (2 ulps, inside the 12 that slab_exit_widening and slab_cull_distance allow).
struct FusedSlabRay {
    glm::vec3 inv_dir, entry_offset, exit_offset;
};

/// The fused offsets origin * inv_dir rounded down (exit) and up (entry), per SSE lane; returns
/// the bit mask of the lanes where inv_dir and both offsets are finite (|x| < inf, which NaN
/// fails too). The FMA would meet inf - inf elsewhere.
inline int fused_slab_offsets(__m128 origin, __m128 inv_dir, __m128& exit_offset,
                              __m128& entry_offset) {
    round_outwards(_mm_mul_ps(origin, inv_dir), exit_offset, entry_offset);
    auto finite = [](__m128 x) {
        return _mm_cmplt_ps(_mm_andnot_ps(_mm_set1_ps(-0.0f), x),
                            _mm_set1_ps(std::numeric_limits<float>::infinity()));
    };
    return _mm_movemask_ps(
        _mm_and_ps(_mm_and_ps(finite(inv_dir), finite(exit_offset)), finite(entry_offset)));
}

/// The fused constants of a ray, or nothing when an inverse direction or an offset is not
/// finite (a zero or subnormal direction component, or an origin far out): the ray then takes
/// slab_entry's form instead.
inline std::optional<FusedSlabRay> fused_slab_ray(const glm::vec3& origin,
                                                  const glm::vec3& inv_dir) {
    __m128 down, up;
    if ((fused_slab_offsets(_mm_setr_ps(origin.x, origin.y, origin.z, 0.0f),
                            _mm_setr_ps(inv_dir.x, inv_dir.y, inv_dir.z, 1.0f), down, up) &
         7) != 7)
        return std::nullopt;
    alignas(16) float d[4], u[4];
    _mm_store_ps(d, down);
    _mm_store_ps(u, up);
    return FusedSlabRay{inv_dir, {u[0], u[1], u[2]}, {d[0], d[1], d[2]}};
}

/// slab_entry in the fused form. The entry and exit planes are picked by the direction's sign;
/// with every operand finite no distance is NaN. The nearest exit is widened once, which is
/// widening each (x -> x * w rounds monotonically).
inline float fused_slab_entry(const Aabb& box, const FusedSlabRay& r, float t_min, float t_max) {
    float enter = t_min, exit = std::numeric_limits<float>::infinity();
    for (int a = 0; a < 3; ++a) {
        const bool negative = std::signbit(r.inv_dir[a]);
        const float near =
            std::fma(negative ? box.hi[a] : box.lo[a], r.inv_dir[a], -r.entry_offset[a]);
        const float far =
            std::fma(negative ? box.lo[a] : box.hi[a], r.inv_dir[a], -r.exit_offset[a]);
        enter = std::max(enter, near);
        exit = std::min(exit, far);
    }
    exit = std::min(exit * slab_exit_widening, slab_cull_distance(t_max));
    return enter <= exit ? enter : std::numeric_limits<float>::infinity();
}

}  // namespace glint
