#include "render/debug_integrator.h"

#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "render/bsdf.h"
#include "render/material_eval.h"
#include "render/sampling.h"
#include "render/surface.h"

namespace glint {
namespace {

/// Ambient occlusion looks this far, as a fraction of the scene's size: far enough for contact
/// shadows and creases, near enough that open scenes are not uniformly dark.
constexpr float ao_radius_fraction = 0.1f;

}  // namespace

DebugIntegrator::DebugIntegrator(const Tracer& tracer, DebugView view, const RayCone& camera_cone)
    : tracer_(tracer), view_(view), camera_cone_(camera_cone) {
    const Aabb& b = tracer.scene().bounds;
    const float d = glm::length(b.hi - b.lo);
    scene_size_ = std::isfinite(d) && d > 0.0f ? d : 1.0f;
}

SampleResult DebugIntegrator::li(const Ray& ray, Sampler& sampler) const {
    SampleResult out;
    out.rays = 1;
    Rng& rng = sampler.incidental();
    const std::optional<Hit> hit = tracer_.closest(ray, true, &rng);
    if (!hit) {
        out.depth = std::numeric_limits<float>::infinity();
        return out;
    }
    const Scene& scene = tracer_.scene();
    const SurfacePoint s = surface_at(scene, ray, *hit);
    const ShadingParams params = shading_params(scene, s, camera_cone_.width_at(hit->t));
    const auto [ng, ns] = facing_normals(s, params.normal, ray);
    out.hit = true;
    out.depth = hit->t;
    out.position = s.position;
    out.normal = ns;
    out.albedo = bsdf_at(s, params, ns, ray).albedo(params.base_color);
    switch (view_) {
        case DebugView::normals:
            out.radiance = 0.5f + 0.5f * ns;
            break;
        case DebugView::albedo:
            out.radiance = out.albedo;
            break;
        case DebugView::depth:
            out.radiance = glm::vec3(hit->t * glm::length(ray.dir) / scene_size_);
            break;
        case DebugView::ao: {
            const glm::vec3 wi = Frame(ns).to_world(sample_cosine_hemisphere(sampler.get_2d(0)));
            if (glm::dot(wi, ng) <= 0.0f) break;
            const glm::vec3 origin =
                offset_ray_origin(s.shading_position, s.position_error, ng, wi);
            ++out.rays;
            const Ray ao_ray =
                leaving(Ray{origin, wi, 0.0f, ao_radius_fraction * scene_size_}, *hit);
            if (!tracer_.occluded(ao_ray, &rng)) out.radiance = glm::vec3(params.occlusion);
            break;
        }
    }
    return out;
}

}  // namespace glint
