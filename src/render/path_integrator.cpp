#include "render/path_integrator.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>

#include "geometry/ray_offset.h"
#include "render/bsdf.h"
#include "render/dispersion.h"
#include "render/material_eval.h"
#include "render/media.h"
#include "render/punctual_light.h"
#include "render/sampling.h"
#include "render/shadow_rays.h"
#include "render/surface.h"

namespace glint {
namespace {

/// Russian roulette starts after this many bounces that scattered (were not deltas): a path
/// through glass or off mirrors carries all its light across them and is not judged there,
/// since ending it would only add noise (the view through a glass ball, and the floor lit
/// through it, had most of their noise from roulette at its surfaces).
constexpr int rr_depth = 3;
/// ... or after this many bounces of any kind, so that a path between perfect mirrors ends too.
constexpr int rr_depth_through_deltas = 16;
/// The deepest vertex that may still draw stratified numbers (see `deep` in trace()).
constexpr int max_stratified_depth = 9;
/// How far a ray cone opens after a glossy or diffuse bounce, in radians: indirect rays see
/// textures through a wide footprint, which removes their aliasing noise at no visible cost.
constexpr float scattered_cone_spread = 0.2f;

/// The power heuristic with beta = 2, written as a ratio so that huge densities (near-delta
/// lobes) cannot overflow to inf / inf.
float power_heuristic(float pdf_a, float pdf_b) {
    if (!(pdf_a > 0.0f)) return 0.0f;
    const float r = pdf_b / pdf_a;
    return 1.0f / (1.0f + r * r);
}

/// A scattering point as the light sampling routines need it.
struct Vertex {
    const Scene& scene;
    const SurfacePoint& s;
    const Hit& hit;  ///< The triangle s lies on, which rays leaving s skip.
    glm::vec3 ng;    ///< Geometric normal on the side the ray arrived from.
    glm::vec3 ns;    ///< Shading normal on the same side.
    const Bsdf& bsdf;
    /// The absorption of the media on the ray's side of the surface and across it.
    const glm::vec3& absorption_above;
    const glm::vec3& absorption_below;
    bool absorbing;  ///< Either side is inside a medium (absorbing or not).

    /// wi leaves on the same side of both normals, so shading normals cannot leak light through
    /// the geometry.
    bool consistent(const glm::vec3& wi) const {
        const float a = glm::dot(ng, wi), b = glm::dot(ns, wi);
        return (a > 0.0f && b > 0.0f) || (a < 0.0f && b < 0.0f);
    }
    /// Where a ray towards wi starts: above the surface for reflection (from the
    /// terminator-corrected point), below it for transmission.
    glm::vec3 origin_towards(const glm::vec3& wi) const {
        return glm::dot(ng, wi) > 0.0f
                   ? offset_ray_origin(s.shading_position, s.position_error, ng, wi)
                   : offset_ray_origin(s.position, s.position_error, ng, wi);
    }
    /// What the medium towards wi lets through over `distance` (Beer-Lambert).
    glm::vec3 transmittance(const glm::vec3& wi, float distance) const {
        return beer_lambert(glm::dot(ng, wi) > 0.0f ? absorption_above : absorption_below,
                            distance);
    }
};

/// Light from one power-chosen point on an emissive triangle, MIS-weighted against BSDF sampling.
glm::vec3 sample_area_light(const ShadowRays& shadows, const AreaLights& lights, const Vertex& v,
                            float u_light, glm::vec2 u_point, Rng& rng, uint32_t& rays) {
    const AreaLightSample ls = lights.sample(u_light, u_point);
    const glm::vec3 to_light = ls.position - v.s.position;
    const float d2 = glm::dot(to_light, to_light);
    if (!(d2 > 0.0f)) return glm::vec3(0.0f);
    const float d = std::sqrt(d2);
    const glm::vec3 wi = to_light / d;
    if (!v.consistent(wi)) return glm::vec3(0.0f);
    const glm::vec3 f = v.bsdf.eval(wi);
    if (f == glm::vec3(0.0f)) return glm::vec3(0.0f);
    const Scene& scene = v.scene;
    const Material& light_material = scene.materials[hit_material(scene, ls.hit)];
    glm::vec3 le;
    if (light_material.emissive_texture.texture < 0) {
        // Uniform emission needs no surface point, only the side the light is seen from.
        le = emission(light_material, glm::dot(ls.normal, wi) < 0.0f, glm::vec3(1.0f));
    } else {
        Hit on_light = ls.hit;
        on_light.t = d;
        le = emission(scene, surface_at(scene, Ray{v.s.position, wi}, on_light));
    }
    const float cos_light = std::abs(glm::dot(ls.normal, wi));
    if (le == glm::vec3(0.0f) || !(cos_light > 0.0f)) return glm::vec3(0.0f);
    // The segment between the two offset end points, shortened by a relative epsilon so that it
    // stops before the light's own surface at any scale.
    const glm::vec3 origin = v.origin_towards(wi);
    const glm::vec3 target = offset_ray_origin(ls.position, ls.position_error, ls.normal, -wi);
    ++rays;
    glm::vec3 through = le;  // What arrives: the emission, times what walls and media pass.
    if (!shadows.visible(leaving(Ray{origin, target - origin, 0.0f, 1.0f - 1e-4f}, v.hit), &rng,
                         through))
        return glm::vec3(0.0f);
    if (v.absorbing) through *= v.transmittance(wi, d);
    const float pdf_light = ls.pdf_area * d2 / cos_light;
    return f * through * (power_heuristic(pdf_light, v.bsdf.pdf(wi)) / pdf_light);
}

/// Light from every punctual light (delta lights: no MIS, BSDF sampling can never hit them).
glm::vec3 sample_punctual_lights(const ShadowRays& shadows, const Vertex& v, Rng& rng,
                                 uint32_t& rays) {
    glm::vec3 sum(0.0f);
    for (const Light& light : v.scene.lights) {
        const std::optional<LightSample> ls = illuminate(light, v.s.position);
        if (!ls || !v.consistent(ls->wi)) continue;
        const glm::vec3 f = v.bsdf.eval(ls->wi);
        if (f == glm::vec3(0.0f)) continue;
        ++rays;
        glm::vec3 through = ls->irradiance;
        const Ray ray = leaving(Ray{v.origin_towards(ls->wi), ls->wi, 0.0f, ls->distance}, v.hit);
        if (!shadows.visible(ray, &rng, through)) continue;
        if (v.absorbing) through *= v.transmittance(ls->wi, ls->distance);
        sum += f * through;
    }
    return sum;
}

/// Light from one environment direction drawn by the environment's own importance sampling.
glm::vec3 sample_environment(const ShadowRays& shadows, const Environment& env, const Vertex& v,
                             glm::vec2 u, Rng& rng, uint32_t& rays) {
    const EnvSample es = env.sample(u);
    if (!(es.pdf > 0.0f) || es.radiance == glm::vec3(0.0f) || !v.consistent(es.wi))
        return glm::vec3(0.0f);
    const glm::vec3 f = v.bsdf.eval(es.wi);
    if (f == glm::vec3(0.0f)) return glm::vec3(0.0f);
    ++rays;
    glm::vec3 through = es.radiance;
    if (v.absorbing) {
        through *= v.transmittance(es.wi, std::numeric_limits<float>::infinity());
        if (through == glm::vec3(0.0f)) return glm::vec3(0.0f);
    }
    if (!shadows.visible(leaving(Ray{v.origin_towards(es.wi), es.wi}, v.hit), &rng, through))
        return glm::vec3(0.0f);
    return f * through * (power_heuristic(es.pdf, v.bsdf.pdf(es.wi)) / es.pdf);
}

/// The sampler dimensions a bounce uses, 1D and 2D alike: 1D light choice, lobe choice and
/// Russian roulette; 2D point on the light, environment direction and BSDF direction.
constexpr uint32_t dimensions_per_bounce = 3;

}  // namespace

SampleResult PathIntegrator::trace(const Ray& camera_ray, Sampler& sampler,
                                   bool first_hit_only) const {
    const Scene& scene = tracer_.scene();
    Rng& rng = sampler.incidental();  // For stochastic transparency, drawn as often as it meets.
    SampleResult out;
    Ray ray = camera_ray;
    RayCone cone = options_.camera_cone;
    glm::vec3 beta(1.0f);
    // The product of the eta^2 factors refraction has divided beta by: Russian roulette judges
    // beta without them, so that a path does not die inside glass for the radiance it will get
    // back on leaving.
    float eta_scale = 1.0f;
    MediumStack media;         // The volumes the path is inside.
    float wavelength = 0.0f;   // In nm, once a dispersive volume has chosen one (else 0).
    float pdf_bsdf = 0.0f;     // Solid-angle pdf of the last BSDF sample.
    bool delta_bounce = true;  // The last bounce could not have been light-sampled (or none yet).
    float env_scale = 1.0f;    // The direct integrator's ambient occlusion, once known.
    glm::vec3 last_position(0.0f);  // Of the vertex the last BSDF sample left from.
    int scattered = 0;              // Bounces that were not deltas (for Russian roulette).
    for (int depth = 0;; ++depth) {
        // Each bounce's decisions have dimensions of their own, whichever of them a path uses.
        const uint32_t dim = uint32_t(depth) * dimensions_per_bounce;
        // Past the sampler's stratified bounces, a path that has scattered fewer than rr_depth
        // times (the rest of its bounces were deltas: glass, mirrors) keeps stratified numbers,
        // from dimensions after the pixel's: the view through a glass shell reaches the floor
        // behind it five vertices deep. Paths of opaque scenes never get here.
        const bool deep = dim >= Sampler::stratified_dimensions && scattered < rr_depth &&
                          depth < max_stratified_depth;
        const uint32_t deep_dim =
            Sampler::pixel_dimension + 1 + dim - Sampler::stratified_dimensions;
        auto u1 = [&](uint32_t k) {
            return deep ? sampler.stratified_1d(deep_dim + k) : sampler.get_1d(dim + k);
        };
        auto u2 = [&](uint32_t k) {
            return deep ? sampler.stratified_2d(deep_dim + k) : sampler.get_2d(dim + k);
        };
        ++out.rays;
        const std::optional<Hit> hit = tracer_.closest(ray, depth == 0, &rng);
        if (!media.empty()) {
            // Absorption along the segment; none of the environment's light gets through a
            // medium without end (a volume whose mesh is not closed).
            const float distance =
                hit ? hit->t * glm::length(ray.dir) : std::numeric_limits<float>::infinity();
            beta *= beer_lambert(media.absorption(), distance);
            if (beta == glm::vec3(0.0f)) break;
        }
        if (!hit) {
            if (!environment_.is_black()) {
                // A uniform environment is found by BSDF sampling alone (see below).
                const float weight = delta_bounce || environment_.is_uniform()
                                         ? 1.0f
                                         : power_heuristic(pdf_bsdf, environment_.pdf(ray.dir));
                out.radiance += beta * environment_.eval(ray.dir) * (weight * env_scale);
            }
            if (depth == 0) out.depth = std::numeric_limits<float>::infinity();
            break;
        }
        const SurfacePoint s = surface_at(scene, ray, *hit);
        ShadingParams params = shading_params(scene, s, cone.width_at(hit->t));
        // A volume's surface leads into or out of its medium, refracting by the ratio of the
        // indices on its two sides.
        const bool volume = !params.thin_walled &&
                            (params.transmission > 0.0f || params.diffuse_transmission > 0.0f);
        const Material& material = scene.materials[s.material];
        if (volume && params.dispersion > 0.0f && params.transmission > 0.0f &&
            wavelength == 0.0f) {
            // The first dispersive glass: from here on the path follows one wavelength, drawn
            // from the (stratified) Russian roulette dimension of the bounces roulette skips.
            const float u = depth + 1 < rr_depth ? u1(2) : rng.next_float();
            wavelength = shortest_wavelength + (longest_wavelength - shortest_wavelength) * u;
            beta *= wavelength_weight(wavelength);
        }
        const float ior = wavelength > 0.0f
                              ? dispersive_ior(params.ior, params.dispersion, wavelength)
                              : params.ior;
        // The media beyond the surface, where a transmitted direction leads (only volumes
        // change them; the copy is made only for those).
        std::optional<MediumStack> across;
        if (volume) {
            across = media.crossed(s.material, material, ior, s.front_face);
            params.relative_ior = media.relative_ior(*across, ior, s.front_face);
        }
        const auto [ng, ns] = facing_normals(s, params.normal, ray);
        if (depth == 0) {
            out.hit = true;
            out.depth = hit->t;
            out.position = s.position;
            out.normal = ns;
            out.albedo = params.base_color;
            if (options_.apply_occlusion) env_scale = params.occlusion;
            if (first_hit_only) break;
        }

        // Emission reached by the BSDF sample: full weight at the camera and after a delta
        // bounce, else the MIS weight against having sampled the same point as a light.
        if (params.emission != glm::vec3(0.0f)) {
            float weight = 1.0f;
            if (!delta_bounce) {
                const float d2 = glm::dot(s.position - last_position, s.position - last_position);
                const float cos_light =
                    std::abs(glm::dot(s.geometric_normal, ray.dir)) / glm::length(ray.dir);
                const float pdf_light = area_lights_.pdf_area(*hit) * d2 / cos_light;
                weight = power_heuristic(pdf_bsdf, pdf_light);
            }
            out.radiance += beta * params.emission * weight;
        }
        if (params.unlit) {
            // KHR_materials_unlit: the surface shows its base colour and reflects nothing; like
            // emission it is never light-sampled, so it counts with full weight.
            out.radiance += beta * params.base_color;
            break;
        }
        if (depth >= options_.max_depth + 1) break;

        const Bsdf bsdf = bsdf_at(s, params, ns, ray);
        if (depth == 0) out.albedo = bsdf.albedo(params.base_color);
        if (bsdf.is_black()) break;
        const glm::vec3& below = across ? across->absorption() : media.absorption();
        const bool absorbing = !media.empty() || (across && !across->empty());
        const Vertex v{scene, s, *hit, ng, ns, bsdf, media.absorption(), below, absorbing};
        if (!bsdf.only_delta_lobes()) {
            glm::vec3 direct = sample_punctual_lights(shadow_rays_, v, rng, out.rays);
            if (!area_lights_.empty())
                direct +=
                    sample_area_light(shadow_rays_, area_lights_, v, u1(0), u2(0), rng, out.rays);
            // A uniform environment is not sampled as a light: drawn uniformly over the sphere,
            // half its directions lie below the surface and none follows the BSDF, so its MIS
            // share only adds variance to what BSDF sampling finds alone (with no variance at
            // all for an unoccluded Lambertian point), and costs a shadow ray. Cycles does the
            // same with a constant world.
            if (!environment_.is_black() && !environment_.is_uniform())
                direct += sample_environment(shadow_rays_, environment_, v, u2(1), rng, out.rays) *
                          env_scale;
            out.radiance += beta * direct;
        }

        // Continue, after the last vertex too: its BSDF sample carries the other half of the
        // MIS estimate of direct light, collected as emission one vertex later.
        const std::optional<BsdfSample> bs = bsdf.sample(u1(1), u2(2));
        if (!bs || !v.consistent(bs->wi)) break;
        beta *= bs->weight;
        if (volume && glm::dot(ng, bs->wi) < 0.0f) {
            media = *across;
            eta_scale *= params.relative_ior * params.relative_ior;
        }
        if (!bs->straight) {
            // Straight through a thin wall the path continues the previous vertex's sample:
            // light sampling there saw through the wall, so what this path finds is weighted
            // against it as if the wall were not there.
            pdf_bsdf = bs->pdf;
            delta_bounce = bs->delta;
            last_position = s.position;
        }
        cone.width = cone.width_at(hit->t);  // The footprint here, before the cone widens.
        if (!delta_bounce) cone.spread = std::max(cone.spread, scattered_cone_spread);
        if (!bs->delta) ++scattered;
        if (scattered >= rr_depth || depth + 1 >= rr_depth_through_deltas) {
            // Survival goes by the square root of the path's throughput, as Cycles' does, not by
            // the throughput itself: a dim path lives longer, and its light is spread over more
            // survivors. On the Cornell box the error at equal spp fell by 13 % and the time
            // rose by 6 %; a cube root gained no more. The cap still ends paths that lose no light.
            const glm::vec3 judged = beta * eta_scale;
            const float survive =
                std::min(0.95f, std::sqrt(std::max(judged.r, std::max(judged.g, judged.b))));
            if (!(u1(2) < survive)) break;
            beta /= survive;
        }
        ray = leaving(Ray{v.origin_towards(bs->wi), bs->wi}, *hit);
    }
    return out;
}

}  // namespace glint
