#include "render/shadow_rays.h"

#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "render/bsdf.h"
#include "render/material_eval.h"
#include "render/surface.h"

namespace glint {
namespace {

/// Walls a shadow ray passes through before it counts as blocked: a bound on the work per ray
/// (a stack of glass panes beyond it lets through next to nothing anyway).
constexpr int max_walls = 16;

bool thin_transmissive(const Material& m) {
    return m.thin_walled() && m.transmission_factor > 0.0f;
}

}  // namespace

ShadowRays::ShadowRays(const Tracer& tracer) : tracer_(tracer), see_through_(false) {
    for (const Material& m : tracer.scene().materials) see_through_ |= thin_transmissive(m);
}

glm::vec3 ShadowRays::through_walls(Ray ray, Rng* rng) const {
    const Scene& scene = tracer_.scene();
    glm::vec3 through(1.0f);
    for (int walls = 0; walls < max_walls; ++walls) {
        const std::optional<Hit> hit = tracer_.closest(ray, false, rng);
        if (!hit) return through;
        const SurfacePoint s = surface_at(scene, ray, *hit);
        if (!thin_transmissive(scene.materials[s.material])) return glm::vec3(0.0f);
        const ShadingParams params = shading_params(scene, s);
        const FacingNormals n = facing_normals(s, params.normal, ray);
        through *= bsdf_at(s, params, n.shading, ray).straight_through(glm::normalize(ray.dir));
        if (through == glm::vec3(0.0f)) return through;
        // On along the same line from just beyond the wall, towards the same end point.
        const glm::vec3 origin =
            offset_ray_origin(s.position, s.position_error, n.geometric, ray.dir);
        ray.t_max -= hit->t;
        ray.origin = origin;
        ray.t_min = 0.0f;
        ray = leaving(ray, *hit);
    }
    return glm::vec3(0.0f);
}

}  // namespace glint
