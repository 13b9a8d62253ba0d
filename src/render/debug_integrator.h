#pragma once

#include "render/camera.h"
#include "render/integrator.h"
#include "render/tracer.h"

namespace glint {

/// What a debugging view shows of the first surface each camera ray meets.
enum class DebugView {
    ao,       ///< Ambient occlusion: the unoccluded fraction of the cosine-weighted hemisphere
              ///< within a distance, times the material's occlusionTexture.
    normals,  ///< The world-space shading normal (after normal mapping), as 0.5 + 0.5 n.
    albedo,   ///< The base colour, linear.
    depth,    ///< Distance to the hit divided by the scene's bounding-box diagonal.
};

/// Quick views of a scene's geometry and materials, for finding out why a render looks wrong.
/// Misses are black.
class DebugIntegrator final : public Integrator {
  public:
    DebugIntegrator(const Tracer& tracer, DebugView view, const RayCone& camera_cone = {});

    SampleResult li(const Ray& ray, Sampler& sampler) const override;

  private:
    const Tracer& tracer_;
    DebugView view_;
    RayCone camera_cone_;
    float scene_size_;  ///< The bounding-box diagonal: the depth scale and the AO radius's.
};

}  // namespace glint
