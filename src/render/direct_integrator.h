#pragma once

#include "render/path_integrator.h"

namespace glint {

/// Direct lighting only: the path tracer stopped after its first bounce (max depth 0), with the
/// environment's light darkened by the material's occlusionTexture. Every light type is sampled
/// exactly as in full path tracing, so the two integrators agree on direct light by
/// construction; this one is the quick preview and the debugging view of light setups.
class DirectIntegrator final : public PathIntegrator {
  public:
    DirectIntegrator(const Tracer& tracer, const Environment& environment,
                     const RayCone& camera_cone = {})
        : PathIntegrator(tracer, environment, PathOptions{0, true, camera_cone}) {}
};

}  // namespace glint
