#pragma once

#include "render/environment.h"
#include "render/integrator.h"
#include "render/tracer.h"

namespace glint {

/// Direct lighting: Lambertian diffuse of the base colour under every punctual light (with
/// shadow rays), emission, and one cosine-sampled environment ray per sample for ambient light.
class DirectIntegrator final : public Integrator {
  public:
    DirectIntegrator(const Tracer& tracer, const Environment& environment)
        : tracer_(tracer), environment_(environment) {}

    SampleResult li(const Ray& ray, Rng& rng) const override;

  private:
    const Tracer& tracer_;
    const Environment environment_;  ///< A copy, so that a temporary passed in cannot dangle.
};

}  // namespace glint
