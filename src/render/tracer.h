#pragma once

#include <optional>

#include "accel/accelerator.h"
#include "render/rng.h"
#include "scene/scene.h"

namespace glint {

/// Ray queries against the scene as materials see it: hits on alpha-masked texels are passed
/// through, and so, stochastically, are alpha-blended ones (with probability 1 - alpha, drawn
/// from the caller's random stream, so that on average they let through the right fraction of
/// light). Wraps the accelerator, which knows only triangles.
class Tracer {
  public:
    Tracer(const Scene& scene, const Accelerator& accel);

    /// The nearest hit that is not cut away by an alpha mask. With cull_back_faces (for camera
    /// rays) the backs of single-sided materials are passed through too, as glTF's doubleSided
    /// false asks, except blended ones, whose far side shows through their front; other rays
    /// see both sides, so closed single-sided meshes still cast shadows.
    /// Without an Rng, blended surfaces are opaque.
    std::optional<Hit> closest(Ray ray, bool cull_back_faces = false, Rng* rng = nullptr) const;
    /// Whether any opaque (not masked-out, not passed-through) surface lies on the segment.
    bool occluded(const Ray& ray, Rng* rng = nullptr) const;

    const Scene& scene() const { return scene_; }

  private:
    const Scene& scene_;
    const Accelerator& accel_;
    bool has_masks_;  ///< No masks: occlusion can use the accelerator's any-hit query directly.
    bool has_blends_;
};

}  // namespace glint
