#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "geometry/instance.h"
#include "geometry/ray.h"

namespace glint {

/// The nearest hit of a ray: distance, barycentrics of corners 1 and 2, the index of the
/// triangle in the array it was built from, and which instance of that array it hit
/// (no_instance: the scene's own world-space triangles).
struct Hit {
    float t, u, v;
    uint32_t prim;
    uint32_t instance = no_instance;
};

/// `ray` as a ray that leaves the surface of `hit`: it skips that triangle.
inline Ray leaving(Ray ray, const Hit& hit) {
    ray.skip_prim = hit.prim;
    ray.skip_instance = hit.instance;
    return ray;
}

/// `ray` as the ray of one triangle array that `instance` places (no_instance: the scene's
/// own): the triangle it skips is kept only when it is of that array.
inline Ray within(Ray ray, uint32_t instance) {
    if (ray.skip_instance != instance) ray.skip_prim = no_prim;
    ray.skip_instance = no_instance;
    return ray;
}

/// Whether a hit at distance t on triangle prim replaces `best`: nearer, or as near and of a
/// lower index. Ties (a ray through the edge two triangles share) then go the same way whatever
/// the traversal order, so every kernel and every tree shape returns the same triangle.
inline bool replaces(const std::optional<Hit>& best, float t, uint32_t prim) {
    return !best || t < best->t || (t == best->t && prim < best->prim);
}
/// The same across instances: as near and of a lower instance, or of the same and a lower
/// triangle index.
inline bool replaces(const std::optional<Hit>& best, const Hit& hit) {
    if (!best || hit.t < best->t) return true;
    if (hit.t != best->t) return false;
    return hit.instance != best->instance ? hit.instance < best->instance : hit.prim < best->prim;
}

/// Whether the accelerators test boxes in the fused form (geometry/aabb.h's fused_slab_entry):
/// in builds with FMA (GLINT_AVX2), where it is faster, and then in every accelerator and node
/// kernel alike, so that all of them visit the same leaves and return the same hits.
#ifdef __FMA__
inline constexpr bool fused_slab_tests = true;
#else
inline constexpr bool fused_slab_tests = false;
#endif

/// What the renderer needs from a ray-tracing kernel. The BVH implements it; a faster kernel (or
/// Embree, for comparison) can replace it without the renderer noticing.
class Accelerator {
  public:
    virtual ~Accelerator() = default;
    /// The nearest hit with t in [ray.t_min, ray.t_max], if any, on any triangle but
    /// ray.skip_prim.
    virtual std::optional<Hit> intersect(const Ray& ray) const = 0;
    /// Whether anything but ray.skip_prim is hit with t in [ray.t_min, ray.t_max]; stops at the
    /// first hit found.
    virtual bool occluded(const Ray& ray) const = 0;
    /// Bytes of memory held by the structure (nodes and triangle data).
    virtual std::size_t memory_bytes() const = 0;
};

}  // namespace glint
