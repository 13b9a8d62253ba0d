#pragma once

#include "render/area_lights.h"
#include "render/environment.h"
#include "render/integrator.h"
#include "render/tracer.h"

namespace glint {

/// Unidirectional path tracing with next-event estimation: at every bounce one point on an
/// emissive triangle (chosen by power) and every punctual light are sampled with shadow rays,
/// and the BSDF-sampled continuation that hits an emitter is weighted against the light sample
/// by the power heuristic (Veach 1997), so that neither strategy's variance dominates. Russian
/// roulette ends paths without bias after `rr_depth` bounces.
/// Materials are Lambertian in the base colour for now; GGX specular comes with the
/// metallic-roughness work.
class PathIntegrator final : public Integrator {
  public:
    PathIntegrator(const Tracer& tracer, const AreaLights& area_lights,
                   const Environment& environment, int max_depth)
        : tracer_(tracer),
          area_lights_(area_lights),
          environment_(environment),
          max_depth_(max_depth) {}

    SampleResult li(const Ray& ray, Rng& rng) const override;

  private:
    const Tracer& tracer_;
    const AreaLights& area_lights_;
    const Environment environment_;  ///< A copy, so that a temporary passed in cannot dangle.
    int max_depth_;                  ///< Bounces after the first hit; 0 = direct lighting only.
};

}  // namespace glint
