#include "render/sheen.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

#include "render/lookup_table.h"
#include "render/sampling.h"

namespace glint::sheen {
namespace {

/// The smallest sheenRoughness used, as three.js clamps it: alpha = 0.0049.
constexpr float min_roughness = 0.07f;

/// The extension's alpha is sheenRoughness squared (its implementation notes: alpha_g =
/// sheenRoughness * sheenRoughness), as for the GGX lobes.
float alpha_of(float roughness) {
    const float r = std::clamp(roughness, min_roughness, 1.0f);
    return r * r;
}

/// Estevez and Kulla's fit of log Lambda, interpolated between its alpha = 0 and alpha = 1
/// coefficients by (1 - alpha)^2.
float log_lambda_fit(float x, float alpha) {
    const float t = (1.0f - alpha) * (1.0f - alpha);
    const auto mix = [t](float at_one, float at_zero) { return at_one + t * (at_zero - at_one); };
    const float a = mix(21.5473f, 25.3245f), b = mix(3.82987f, 3.32435f);
    const float c = mix(0.19823f, 0.16801f), d = mix(-1.97760f, -1.27393f);
    const float e = mix(-4.32054f, -4.85967f);
    return a / (1.0f + b * std::pow(x, c)) + d * x + e;
}

/// reflectance() with both Lambdas given; wo and wi above the surface.
float reflectance(const glm::vec3& wo, float lambda_o, const glm::vec3& wi, float lambda_i,
                  float roughness) {
    const glm::vec3 h = glm::normalize(wo + wi);
    const float visibility = 1.0f / ((1.0f + lambda_o + lambda_i) * 4.0f * wo.z * wi.z);
    return distribution(h.z, roughness) * visibility * wi.z;
}

constexpr int table_size = 32;

/// E(mu, roughness) = the integral of reflectance over the hemisphere of wi, by the midpoint
/// rule in (cos theta_i, phi_i), in which dw = dcos dphi and the integrand stays bounded at
/// grazing angles (cosine-weighted sampling there read E 5 % low). Indexed by sqrt(mu), as E
/// changes fastest at grazing angles, where an underestimate would let the sheen and the base
/// reflect more than comes in.
struct SheenAlbedoTable {
    LookupTable2D<table_size> e;
};

SheenAlbedoTable compute_albedo_table() {
    SheenAlbedoTable t;
    auto& e = t.e;
    constexpr int steps_mu = 96, steps_phi = 48;  // phi over [0, pi]: wo is in the xz plane.
    // The wi grid, and Lambda along it once per roughness: the integrand then costs one pow
    // (the distribution's).
    std::array<glm::vec3, steps_mu * steps_phi> wi;
    for (int a = 0; a < steps_mu; ++a)
        for (int b = 0; b < steps_phi; ++b) {
            const float cos_i = (float(a) + 0.5f) / steps_mu;
            const float phi = pi * (float(b) + 0.5f) / steps_phi;
            const float sin_i = std::sqrt(1.0f - cos_i * cos_i);
            wi[std::size_t(a * steps_phi + b)] = {sin_i * std::cos(phi), sin_i * std::sin(phi),
                                                  cos_i};
        }
    std::array<float, steps_mu> lambda_i;
    for (int j = 0; j < table_size; ++j) {
        const float roughness = e.coordinate(j);
        for (int a = 0; a < steps_mu; ++a)
            lambda_i[std::size_t(a)] = lambda(wi[std::size_t(a * steps_phi)].z, roughness);
        for (int i = 0; i < table_size; ++i) {
            const float mu = std::max(1e-4f, e.coordinate(i) * e.coordinate(i));
            const glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
            const float lambda_o = lambda(mu, roughness);
            double sum = 0.0;
            for (int a = 0; a < steps_mu; ++a)
                for (int b = 0; b < steps_phi; ++b)
                    sum += reflectance(wo, lambda_o, wi[std::size_t(a * steps_phi + b)],
                                       lambda_i[std::size_t(a)], roughness);
            e(i, j) = float(sum * 2.0 * double(pi) / (double(steps_mu) * steps_phi));
        }
    }
    return t;
}

/// compute_albedo_table() as glint-bake-tables wrote it: computing it cost a render with sheen
/// about 150 ms, on one thread, at its first sheen lookup.
constexpr SheenAlbedoTable baked_albedo_table = {
#include "render/baked/sheen_albedo.inc"
};

}  // namespace

float distribution(float cos_h, float roughness) {
    const float inv_alpha = 1.0f / alpha_of(roughness);
    const float sin2 = std::max(0.0f, 1.0f - cos_h * cos_h);
    return (2.0f + inv_alpha) * std::pow(sin2, 0.5f * inv_alpha) / (2.0f * pi);
}

float lambda(float cos_theta, float roughness) {
    const float alpha = alpha_of(roughness);
    const float c = std::abs(cos_theta);
    // The fit holds below 1/2; above, it is continued so that Lambda stays smooth at 1/2.
    return c < 0.5f
               ? std::exp(log_lambda_fit(c, alpha))
               : std::exp(2.0f * log_lambda_fit(0.5f, alpha) - log_lambda_fit(1.0f - c, alpha));
}

float reflectance(const glm::vec3& wo, float lambda_o, const glm::vec3& wi, float roughness) {
    if (!(wo.z > 0.0f) || !(wi.z > 0.0f)) return 0.0f;
    return reflectance(wo, lambda_o, wi, lambda(wi.z, roughness), roughness);
}

float reflectance(const glm::vec3& wo, const glm::vec3& wi, float roughness) {
    return reflectance(wo, lambda(wo.z, roughness), wi, roughness);
}

float directional_albedo(float mu, float roughness) {
    return baked_albedo_table.e.lookup(std::sqrt(std::max(0.0f, mu)), roughness);
}

BakedTable albedo_table(bool recompute) {
    const SheenAlbedoTable t = recompute ? compute_albedo_table() : baked_albedo_table;
    return {"sheen_albedo.inc",
            {t.e.values.begin(), t.e.values.end()},
            {std::size_t(table_size) * table_size}};
}

}  // namespace glint::sheen
