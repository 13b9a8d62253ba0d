#pragma once

#include "render/area_lights.h"
#include "render/camera.h"
#include "render/environment.h"
#include "render/integrator.h"
#include "render/shadow_rays.h"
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
class PathIntegrator : public Integrator {
  public:
    PathIntegrator(const Tracer& tracer, const Environment& environment, const PathOptions& options)
        : tracer_(tracer),
          shadow_rays_(tracer),
          area_lights_(tracer.scene()),
          environment_(environment),
          options_(options) {}
    PathIntegrator(const Tracer& tracer, const Environment& environment, int max_depth,
                   const RayCone& camera_cone = {})
        : PathIntegrator(tracer, environment, PathOptions{max_depth, false, camera_cone}) {}

    SampleResult li(const Ray& ray, Sampler& sampler) const override {
        return trace(ray, sampler, false);
    }
    SampleResult first_hit(const Ray& ray, Sampler& sampler) const override {
        return trace(ray, sampler, true);
    }

  private:
    /// The path from `camera_ray`, or with `first_hit_only` its first hit's AOVs alone.
    SampleResult trace(const Ray& camera_ray, Sampler& sampler, bool first_hit_only) const;

    const Tracer& tracer_;
    const ShadowRays shadow_rays_;   ///< Light sampling's visibility, through thin walls.
    const AreaLights area_lights_;   ///< The scene's emissive triangles, sampled by power.
    const Environment environment_;  ///< A copy, so that a temporary passed in cannot dangle.
    PathOptions options_;
};

}  // namespace glint
