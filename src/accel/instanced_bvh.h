#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <span>
#include <vector>

#include "accel/accelerator.h"
#include "accel/bvh.h"
#include "geometry/aabb.h"
#include "geometry/instance.h"

namespace glint {

/// The two-level structure of instancing (as in Embree and pbrt-v4): every mesh's accelerator
/// is built once in the mesh's own space, and a binary BVH over the instances' world boxes
/// leads a ray to the instances it may hit, where it is moved into the mesh's space (by the
/// inverse map, direction unnormalized, so t means the same in both) and traced there. The
/// scene's own world-space triangles, if any, have an accelerator of their own, traced first.
/// Hits carry their instance; ties go by instance, then triangle, so the nearest hit does not
/// depend on the order in which instances are visited.
class InstancedBvh final : public Accelerator {
  public:
    /// `world` may be null (no world-space triangles); meshes[m] traces mesh m in its own space
    /// and bounds[m] is its box there. The accelerators must outlive this one.
    InstancedBvh(const Accelerator* world, std::vector<const Accelerator*> meshes,
                 std::span<const Aabb> bounds, std::span<const Instance> instances,
                 const BvhOptions& options = {});

    std::optional<Hit> intersect(const Ray& ray) const override;
    bool occluded(const Ray& ray) const override;
    /// This structure's own bytes and those of every accelerator it traces, each once.
    std::size_t memory_bytes() const override;

    /// Bytes an instance costs here, for refusing scenes before they are built.
    static constexpr std::size_t bytes_per_instance =
        sizeof(glm::mat4) + sizeof(uint32_t) * 2 + 2 * sizeof(BvhNode);

  private:
    template <bool any_hit>
    std::optional<Hit> traverse(const Ray& ray) const;

    const Accelerator* world_;
    std::vector<const Accelerator*> meshes_;
    std::vector<BvhNode> nodes_;          ///< Over the instances' world boxes.
    std::vector<uint32_t> instance_ids_;  ///< Leaf order -> instance.
    std::vector<uint32_t> mesh_of_;       ///< Per instance, in leaf order.
    std::vector<glm::mat4> from_world_;   ///< Per instance, in leaf order.
};

}  // namespace glint
