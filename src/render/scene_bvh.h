#pragma once

#include <optional>
#include <vector>

#include "accel/accelerator.h"
#include "accel/instanced_bvh.h"
#include "accel/sequence_bvh.h"
#include "scene/scene.h"

namespace glint {

/// The accelerator of a scene, kept from one pose of an animation to the next: its own
/// triangles' BVH, and with instancing one BVH per instanced mesh (in the mesh's space) under
/// an InstancedBvh. Each triangle BVH follows its geometry by SequenceBvh's refit or rebuild.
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
    BvhOptions options_;
    BvhUpdate mode_;
    SequenceBvh world_{options_, mode_};
    std::vector<SequenceBvh> meshes_;
    std::optional<InstancedBvh> instanced_;
};

/// Bytes the scene's acceleration structures need at most while they are built.
std::size_t estimated_accelerator_bytes(const Scene& scene, float split_budget);

}  // namespace glint
