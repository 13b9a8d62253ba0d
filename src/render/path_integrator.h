#pragma once

#include "render/area_lights.h"
#include "render/camera.h"
#include "render/environment.h"
#include "render/integrator.h"
#include "render/tracer.h"

namespace glint {

struct PathOptions {
    int max_depth = 64;  ///< Bounces after the first hit; 0 = direct lighting only.
    /// Darken the environment's light by the first hit's occlusionTexture (the direct
    /// integrator's ambient term); a path tracer computes occlusion itself and ignores it.
    bool apply_occlusion = false;
    RayCone camera_cone;  ///< The footprint of camera rays, for texture filtering.
};

/// Unidirectional path tracing of glTF's metallic-roughness BSDF with next-event estimation: at
/// every vertex each punctual light, one point on an emissive triangle (chosen by power) and one
/// environment direction are sampled with shadow rays, and the BSDF-sampled continuation that
/// reaches an emitter or the environment is weighted against them by the power heuristic
/// (Veach 1997). Russian roulette ends paths without bias after a few bounces.
class PathIntegrator final : public Integrator {
  public:
    PathIntegrator(const Tracer& tracer, const AreaLights& area_lights,
                   const Environment& environment, const PathOptions& options)
        : tracer_(tracer),
          area_lights_(area_lights),
          environment_(environment),
          options_(options) {}

    SampleResult li(const Ray& ray, Rng& rng) const override;

  private:
    const Tracer& tracer_;
    const AreaLights& area_lights_;
    const Environment environment_;  ///< A copy, so that a temporary passed in cannot dangle.
    PathOptions options_;
};

/// A PathIntegrator with its own table of the scene's emissive triangles.
class PathTracer : public Integrator {
  public:
    PathTracer(const Tracer& tracer, const Environment& environment, const PathOptions& options)
        : lights_(tracer.scene()), path_(tracer, lights_, environment, options) {}
    PathTracer(const Tracer& tracer, const Environment& environment, int max_depth,
               const RayCone& camera_cone = {})
        : PathTracer(tracer, environment, PathOptions{max_depth, false, camera_cone}) {}
    PathTracer(const PathTracer&) = delete;  // path_ refers to lights_.
    PathTracer& operator=(const PathTracer&) = delete;

    SampleResult li(const Ray& ray, Rng& rng) const override { return path_.li(ray, rng); }

  private:
    AreaLights lights_;
    PathIntegrator path_;
};

}  // namespace glint
