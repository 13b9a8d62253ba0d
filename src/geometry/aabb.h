#pragma once

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <limits>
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

/// The one slab test, in pbrt's form, with inv_dir from inverse_direction(). Returns the entry
/// distance, or +inf when the segment [t_min, t_max] misses the box.
/// A ray parallel to a slab whose origin lies exactly on one of its planes gives 0 * inf = NaN
/// for that plane; the comparisons are written so that a NaN bound is ignored, which makes the
/// slab inclusive (flat boxes of axis-aligned quads stay hittable by rays in their plane). A NaN
/// ray is therefore not rejected here: callers reject it once per ray.
inline float slab_entry(const Aabb& box, const glm::vec3& origin, const glm::vec3& inv_dir,
                        float t_min, float t_max) {
    float enter = t_min, exit = t_max;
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

}  // namespace glint
