#pragma once

#include <cstdint>
#include <span>

#include "accel/accelerator.h"

namespace glint {

/// An accelerator built over triangles in another order than their owner's, reporting hits by
/// the owner's numbering: prims[k] is the owner's index of the k-th triangle it was built
/// from. Ties between triangles at the same t go by the built order (Accelerator's rule), so
/// the order chooses which of two coincident surfaces a ray meets. positions is the inverse
/// map (positions[prims[k]] == k), for the triangle a ray skips.
class RenumberedAccelerator final : public Accelerator {
  public:
    RenumberedAccelerator(const Accelerator& inner, std::span<const uint32_t> prims,
                          std::span<const uint32_t> positions)
        : inner_(inner), prims_(prims), positions_(positions) {}

    std::optional<Hit> intersect(const Ray& ray) const override {
        std::optional<Hit> hit = inner_.intersect(inner_ray(ray));
        if (hit) hit->prim = prims_[hit->prim];
        return hit;
    }
    bool occluded(const Ray& ray) const override { return inner_.occluded(inner_ray(ray)); }
    std::size_t memory_bytes() const override {
        return inner_.memory_bytes() + prims_.size_bytes() + positions_.size_bytes();
    }

  private:
    Ray inner_ray(Ray ray) const {
        if (ray.skip_prim < positions_.size()) ray.skip_prim = positions_[ray.skip_prim];
        return ray;
    }

    const Accelerator& inner_;
    std::span<const uint32_t> prims_, positions_;
};

}  // namespace glint
