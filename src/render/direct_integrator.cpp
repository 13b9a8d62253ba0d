#include "render/direct_integrator.h"

#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "render/material_eval.h"
#include "render/punctual_light.h"
#include "render/sampling.h"
#include "render/surface.h"

namespace glint {

SampleResult DirectIntegrator::li(const Ray& ray, Rng& rng) const {
    SampleResult out;
    out.rays = 1;
    const std::optional<Hit> hit = tracer_.closest(ray, true);
    if (!hit) {
        out.radiance = environment_.eval(ray.dir);
        out.depth = std::numeric_limits<float>::infinity();
        return out;
    }
    const Scene& scene = tracer_.scene();
    const SurfacePoint s = surface_at(scene, ray, *hit);
    const glm::vec3 albedo = glm::vec3(base_color(scene, s));
    out.hit = true;
    out.depth = hit->t;
    out.position = s.position;
    out.albedo = albedo;
    out.radiance = emission(scene, s);
    if (scene.materials[s.material].unlit) {
        out.radiance += albedo;  // KHR_materials_unlit: the base colour is the result.
        out.normal = s.front_face ? s.shading_normal : -s.shading_normal;
        return out;
    }

    // Shade the side the ray arrived on: back faces reflect like front faces, with both
    // normals turned towards the viewer.
    const glm::vec3 ng = s.front_face ? s.geometric_normal : -s.geometric_normal;
    const glm::vec3 ns = s.front_face ? s.shading_normal : -s.shading_normal;
    out.normal = ns;
    const glm::vec3 origin = offset_ray_origin(s.shading_position, s.position_error, ng, ng);
    const glm::vec3 diffuse = albedo / pi;

    for (const Light& light : scene.lights) {
        const std::optional<LightSample> ls = illuminate(light, s.position);
        if (!ls) continue;
        const float cos_theta = glm::dot(ns, ls->wi);
        if (cos_theta <= 0.0f || glm::dot(ng, ls->wi) <= 0.0f) continue;
        Ray shadow{origin, ls->wi, 0.0f, ls->distance};
        ++out.rays;
        if (!tracer_.occluded(shadow)) out.radiance += diffuse * ls->irradiance * cos_theta;
    }

    if (!environment_.is_black()) {
        // Cosine sampling makes the Lambertian estimate albedo x L_env (the 1/pi and the cosine
        // cancel against the pdf).
        const glm::vec3 wi =
            Frame(ns).to_world(sample_cosine_hemisphere({rng.next_float(), rng.next_float()}));
        if (glm::dot(wi, ng) > 0.0f) {
            Ray ambient{origin, wi};
            ++out.rays;
            if (!tracer_.occluded(ambient)) out.radiance += albedo * environment_.eval(wi);
        }
    }
    return out;
}

}  // namespace glint
