#pragma once

#include <optional>
#include <vector>

#include "accel/accelerator.h"
#include "accel/instanced_bvh.h"
#include "accel/renumbered_accelerator.h"
#include "accel/sequence_bvh.h"
#include "scene/scene.h"

namespace glint {

/// The accelerator of a scene, kept from one pose of an animation to the next: its own
/// triangles' BVH, and with instancing one BVH per instanced mesh (in the mesh's space) under
/// an InstancedBvh. Each triangle BVH follows its geometry by SequenceBvh's refit or rebuild.
/// A geometry's BVH is built over its triangles with those of volumes last (see
/// volumes_last()), which decides ties: where a volume's face and another surface coincide, a
/// ray meets the other surface.
class SceneBvh {
  public:
    SceneBvh(const BvhOptions& options, BvhUpdate mode) : options_(options), mode_(mode) {}

    /// The accelerator of the scene as it is now; valid until the next call. Without
    /// instances, the one triangle BVH itself.
    const Accelerator& update(const Scene& scene);

    /// Builds and refits over all the triangle BVHs.
    int builds() const;
    int refits() const;

  private:
    /// One geometry's BVH, the order it is built in (empty: the geometry's own) and its
    /// inverse, and the view of it that reports the geometry's own triangle numbers.
    struct Part {
        SequenceBvh bvh;
        std::vector<uint32_t> order, positions;
        std::optional<RenumberedAccelerator> view;
        int retired_builds = 0, retired_refits = 0;  ///< Of trees given up when the order changed.
    };
    const Accelerator& update(Part& part, const Geometry& geometry,
                              const std::vector<Material>& materials);

    BvhOptions options_;
    BvhUpdate mode_;
    Part world_{SequenceBvh(options_, mode_), {}, {}, {}};
    std::vector<Part> meshes_;
    std::optional<InstancedBvh> instanced_;
};

/// The order in which a geometry's triangles are best built into its BVH: every triangle of a
/// volume (a material that refracts into a medium) after every other, each group in its own
/// order; empty when that is the geometry's own order. Where a volume's face lies in another
/// surface (glass resting on a floor), a ray meets both at the same t and the tie goes to the
/// first built: the floor. Were it the glass, a ray leaving the glass there would start past
/// the floor, offset through both, and see whatever lies beyond it.
std::vector<uint32_t> volumes_last(const Geometry& geometry,
                                   const std::vector<Material>& materials);

/// Bytes the scene's acceleration structures need at most while they are built.
std::size_t estimated_accelerator_bytes(const Scene& scene, float split_budget);

}  // namespace glint
