#pragma once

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
inline glm::vec3 inverse_direction(const glm::vec3& d) {
    return 1.0f / (d + glm::vec3(0.0f));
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
/// a microcode assist, and primary rays 4x slower.
inline void round_outwards(float x, float& down, float& up) {
    const float step = std::abs(x) * std::numeric_limits<float>::epsilon() + 0x1p-100f;
    down = x - step;
    up = x + step;
}

/// The per-ray constants of the fused slab test: each plane's distance is bound * inv_dir -
/// origin * inv_dir, one FMA, with the product origin * inv_dir rounded up for entry planes and
/// down for exit planes. Exactly, bound * inv_dir - entry_offset <= (bound - origin) * inv_dir
/// <= bound * inv_dir - exit_offset, so a distance errs only by the rounding of inv_dir and of
/// the FMA (2 ulps, inside the 12 that slab_exit_widening and slab_cull_distance allow).
struct FusedSlabRay {
    glm::vec3 inv_dir, entry_offset, exit_offset;
};

/// The fused constants of a ray, or nothing when an inverse direction or an offset is not
/// finite (a zero or subnormal direction component, or an origin far out): the FMA would then
/// meet inf - inf, and the ray takes slab_entry's form instead.
inline std::optional<FusedSlabRay> fused_slab_ray(const glm::vec3& origin,
                                                  const glm::vec3& inv_dir) {
    FusedSlabRay r{inv_dir, {}, {}};
    for (int a = 0; a < 3; ++a) {
        round_outwards(origin[a] * inv_dir[a], r.exit_offset[a], r.entry_offset[a]);
        if (!std::isfinite(inv_dir[a]) || !std::isfinite(r.exit_offset[a]) ||
            !std::isfinite(r.entry_offset[a]))
            return std::nullopt;
    }
    return r;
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
