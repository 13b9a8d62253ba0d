#pragma once

#include <optional>

#include "accel/accelerator.h"
#include "scene/scene.h"

namespace glint {

/// Ray queries against the scene as materials see it: hits on alpha-masked texels are passed
/// through. Wraps the accelerator, which knows only triangles.
class Tracer {
  public:
    Tracer(const Scene& scene, const Accelerator& accel);

    /// The nearest hit that is not cut away by an alpha mask.
    std::optional<Hit> closest(Ray ray) const;
    /// Whether any opaque (not masked-out) surface lies on the segment.
    bool occluded(const Ray& ray) const;

    const Scene& scene() const { return scene_; }

  private:
    const Scene& scene_;
    const Accelerator& accel_;
    bool has_masks_;  ///< No masks: occlusion can use the accelerator's any-hit query directly.
};

}  // namespace glint
