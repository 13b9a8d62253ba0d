#include "render/path_integrator.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "render/material_eval.h"
#include "render/punctual_light.h"
#include "render/sampling.h"
#include "render/surface.h"

namespace glint {
namespace {

constexpr int rr_depth = 3;

/// The power heuristic with beta = 2.
float power_heuristic(float pdf_a, float pdf_b) {
    const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
    return a / (a + b);
}

/// Light from one power-chosen point on an emissive triangle, MIS-weighted against BSDF sampling.
glm::vec3 sample_area_light(const Tracer& tracer, const AreaLights& lights, const SurfacePoint& s,
                            const glm::vec3& origin, const glm::vec3& ns, const glm::vec3& ng,
                            const glm::vec3& diffuse, Rng& rng, uint32_t& rays) {
    const AreaLightSample ls =
        lights.sample(rng.next_float(), {rng.next_float(), rng.next_float()});
    const glm::vec3 to_light = ls.position - s.position;
    const float d2 = glm::dot(to_light, to_light);
    if (!(d2 > 0.0f)) return glm::vec3(0.0f);
    const glm::vec3 wi = to_light / std::sqrt(d2);
    const float cos_surface = glm::dot(ns, wi);
    if (cos_surface <= 0.0f || glm::dot(ng, wi) <= 0.0f) return glm::vec3(0.0f);
    const Scene& scene = tracer.scene();
    const float d = std::sqrt(d2);
    const SurfacePoint light_point =
        surface_at(scene, Ray{s.position, wi}, Hit{d, ls.u, ls.v, ls.prim});
    const glm::vec3 le = emission(scene, light_point);
    const float cos_light = std::abs(glm::dot(ls.normal, wi));
    if (le == glm::vec3(0.0f) || !(cos_light > 0.0f)) return glm::vec3(0.0f);
    // The segment between the two offset end points, shortened by a relative epsilon so that it
    // stops before the light's own surface at any scale.
    const glm::vec3 target = offset_ray_origin(ls.position, ls.position_error, ls.normal, -wi);
    ++rays;
    if (tracer.occluded(Ray{origin, target - origin, 0.0f, 1.0f - 1e-4f})) return glm::vec3(0.0f);
    const float pdf_light = ls.pdf_area * d2 / cos_light;
    const float pdf_bsdf = cos_surface / pi;
    return diffuse * le * (cos_surface * power_heuristic(pdf_light, pdf_bsdf) / pdf_light);
}

/// Light from every punctual light (delta lights: no MIS, BSDF sampling can never hit them).
glm::vec3 sample_punctual_lights(const Tracer& tracer, const SurfacePoint& s,
                                 const glm::vec3& origin, const glm::vec3& ns, const glm::vec3& ng,
                                 const glm::vec3& diffuse, uint32_t& rays) {
    glm::vec3 sum(0.0f);
    for (const Light& light : tracer.scene().lights) {
        const std::optional<LightSample> ls = illuminate(light, s.position);
        if (!ls) continue;
        const float cos_theta = glm::dot(ns, ls->wi);
        if (cos_theta <= 0.0f || glm::dot(ng, ls->wi) <= 0.0f) continue;
        ++rays;
        if (!tracer.occluded(Ray{origin, ls->wi, 0.0f, ls->distance}))
            sum += diffuse * ls->irradiance * cos_theta;
    }
    return sum;
}

}  // namespace

SampleResult PathIntegrator::li(const Ray& camera_ray, Rng& rng) const {
    const Scene& scene = tracer_.scene();
    SampleResult out;
    Ray ray = camera_ray;
    glm::vec3 beta(1.0f);
    float pdf_bsdf = 0.0f;  // Solid-angle pdf of the last BSDF sample; 0 before the first.
    glm::vec3 last_position(0.0f);
    for (int depth = 0;; ++depth) {
        ++out.rays;
        const std::optional<Hit> hit = tracer_.closest(ray, depth == 0);
        if (!hit) {
            out.radiance += beta * environment_.eval(ray.dir);
            if (depth == 0) out.depth = std::numeric_limits<float>::infinity();
            break;
        }
        const SurfacePoint s = surface_at(scene, ray, *hit);
        const glm::vec3 albedo = glm::vec3(base_color(scene, s));
        const glm::vec3 ng = s.front_face ? s.geometric_normal : -s.geometric_normal;
        const glm::vec3 ns = s.front_face ? s.shading_normal : -s.shading_normal;
        if (depth == 0) {
            out.hit = true;
            out.depth = hit->t;
            out.position = s.position;
            out.normal = ns;
            out.albedo = albedo;
        }

        // Emission reached by the BSDF sample: full weight at the camera, MIS weight after.
        const glm::vec3 le = emission(scene, s);
        if (le != glm::vec3(0.0f)) {
            float weight = 1.0f;
            if (depth > 0) {
                const float d2 = glm::dot(s.position - last_position, s.position - last_position);
                const float cos_light =
                    std::abs(glm::dot(s.geometric_normal, ray.dir)) / glm::length(ray.dir);
                const float pdf_light = area_lights_.pdf_area(hit->prim) * d2 / cos_light;
                weight = power_heuristic(pdf_bsdf, pdf_light);
            }
            out.radiance += beta * le * weight;
        }
        if (scene.materials[s.material].unlit) {
            // KHR_materials_unlit: the surface shows its base colour and reflects nothing; like
            // emission it is never light-sampled, so it counts with full weight.
            out.radiance += beta * albedo;
            break;
        }
        if (depth >= max_depth_ + 1) break;

        const glm::vec3 diffuse = albedo / pi;
        const glm::vec3 origin = offset_ray_origin(s.shading_position, s.position_error, ng, ng);
        glm::vec3 direct = sample_punctual_lights(tracer_, s, origin, ns, ng, diffuse, out.rays);
        if (!area_lights_.empty())
            direct +=
                sample_area_light(tracer_, area_lights_, s, origin, ns, ng, diffuse, rng, out.rays);
        out.radiance += beta * direct;

        // Continue with a cosine-distributed direction (f cos / pdf = albedo), after the last
        // vertex too: its BSDF sample carries the other half of the MIS estimate of direct light,
        // collected as emission one vertex later.
        const glm::vec3 wi =
            Frame(ns).to_world(sample_cosine_hemisphere({rng.next_float(), rng.next_float()}));
        const float cos_theta = glm::dot(ns, wi);
        if (cos_theta <= 0.0f || glm::dot(ng, wi) <= 0.0f) break;
        beta *= albedo;
        pdf_bsdf = cos_theta / pi;
        if (depth + 1 >= rr_depth) {
            const float survive = std::min(0.95f, std::max(beta.r, std::max(beta.g, beta.b)));
            if (!(rng.next_float() < survive)) break;
            beta /= survive;
        }
        last_position = s.position;
        ray = Ray{origin, wi};
    }
    return out;
}

}  // namespace glint
