#include "render/microfacet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "render/fresnel.h"
#include "render/lookup_table.h"
#include "render/sampling.h"

namespace glint::ggx {

float distribution(const glm::vec3& h, glm::vec2 alpha) {
    // 1 / (pi ax ay s^2) with s = (hx/ax)^2 + (hy/ay)^2 + hz^2: a sum of squares, so unlike the
    // isotropic textbook form a2 / (pi (hz^2 (a2 - 1) + 1)^2) it does not cancel near hz = 1.
    const float x = h.x / alpha.x, y = h.y / alpha.y;
    const float s = x * x + y * y + h.z * h.z;
    return 1.0f / (pi * alpha.x * alpha.y * s * s);
}

float distribution(const glm::vec3& h, float alpha) {
    return distribution(h, glm::vec2(alpha));
}

float lambda(const glm::vec3& w, glm::vec2 alpha) {
    const float c2 = w.z * w.z;
    if (!(c2 > 0.0f)) return std::numeric_limits<float>::infinity();
    // alpha^2 tan^2(theta) with the width of w's azimuth: (ax^2 wx^2 + ay^2 wy^2) / wz^2.
    const float x = alpha.x * w.x, y = alpha.y * w.y;
    const float a2_tan2 = (x * x + y * y) / c2;
    return 0.5f * (std::sqrt(1.0f + a2_tan2) - 1.0f);
}

float lambda(const glm::vec3& w, float alpha) {
    return lambda(w, glm::vec2(alpha));
}

float masking(const glm::vec3& w, glm::vec2 alpha) {
    return 1.0f / (1.0f + lambda(w, alpha));
}

float masking(const glm::vec3& w, float alpha) {
    return masking(w, glm::vec2(alpha));
}

float masking_shadowing(const glm::vec3& wo, const glm::vec3& wi, glm::vec2 alpha) {
    return 1.0f / (1.0f + lambda(wo, alpha) + lambda(wi, alpha));
}

float masking_shadowing(const glm::vec3& wo, const glm::vec3& wi, float alpha) {
    return masking_shadowing(wo, wi, glm::vec2(alpha));
}

glm::vec3 sample_visible_normal(const glm::vec3& wo, glm::vec2 alpha, glm::vec2 u) {
    // Stretch the view direction to the hemisphere configuration (alpha = 1), sample the
    // spherical cap of directions visible from it, and unstretch the resulting normal.
    const glm::vec3 v = glm::normalize(glm::vec3(alpha.x * wo.x, alpha.y * wo.y, wo.z));
    const float phi = 2.0f * pi * u.x;
    const float z = (1.0f - u.y) * (1.0f + v.z) - v.z;
    const float sin_theta = std::sqrt(std::clamp(1.0f - z * z, 0.0f, 1.0f));
    const glm::vec3 c(sin_theta * std::cos(phi), sin_theta * std::sin(phi), z);
    const glm::vec3 h = c + v;
    return glm::normalize(glm::vec3(alpha.x * h.x, alpha.y * h.y, std::max(h.z, 0.0f)));
}

glm::vec3 sample_visible_normal(const glm::vec3& wo, float alpha, glm::vec2 u) {
    return sample_visible_normal(wo, glm::vec2(alpha), u);
}

float pdf_visible_normal(const glm::vec3& wo, const glm::vec3& h, glm::vec2 alpha) {
    if (!(wo.z > 0.0f)) return 0.0f;
    return masking(wo, alpha) * std::max(0.0f, glm::dot(wo, h)) * distribution(h, alpha) / wo.z;
}

float pdf_visible_normal(const glm::vec3& wo, const glm::vec3& h, float alpha) {
    return pdf_visible_normal(wo, h, glm::vec2(alpha));
}

namespace {

constexpr int table_size = 32;

/// E(mu, alpha) on a table_size^2 grid over mu, alpha in [0, 1], by stratified visible-normal
/// sampling: with F = 1 each sample's weight f cos / pdf is exactly G2 / G1(wo); with
/// Schlick's F it is that times F(wo.h), whose f0-free part is tabulated as e_schlick.
/// E_avg(alpha) integrates each row exactly as directional_albedo() interpolates it (linearly
/// in mu).
struct AlbedoTables {
    LookupTable2D<table_size> e, e_schlick;
    std::array<float, table_size> e_avg{};
};

AlbedoTables compute_albedo_tables() {
    AlbedoTables t;
    auto& e = t.e;
    constexpr int strata = 32;  // 32 x 32 stratified samples per entry.
    for (int j = 0; j < table_size; ++j) {
        const float alpha = std::max(1e-3f, e.coordinate(j));
        for (int i = 0; i < table_size; ++i) {
            const float mu = std::max(1e-3f, e.coordinate(i));
            const glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
            double sum = 0.0, sum_schlick = 0.0;
            for (int a = 0; a < strata; ++a)
                for (int b = 0; b < strata; ++b) {
                    const glm::vec2 u((float(a) + 0.5f) / strata, (float(b) + 0.5f) / strata);
                    const glm::vec3 h = sample_visible_normal(wo, alpha, u);
                    const glm::vec3 wi = -glm::reflect(wo, h);
                    if (wi.z <= 0.0f) continue;
                    const double w = masking_shadowing(wo, wi, alpha) / masking(wo, alpha);
                    sum += w;
                    sum_schlick += w * schlick_weight(glm::dot(wo, h));
                }
            e(i, j) = float(sum / double(strata * strata));
            t.e_schlick(i, j) = float(sum_schlick / double(strata * strata));
        }
        double integral = 0.0;  // Of E(mu) mu over [0, 1], one linear segment at a time.
        for (int i = 0; i + 1 < table_size; ++i) {
            const double a = e.coordinate(i), b = e.coordinate(i + 1);
            integral += (b - a) * (e(i, j) * (2.0 * a + b) + e(i + 1, j) * (a + 2.0 * b)) / 6.0;
        }
        t.e_avg[std::size_t(j)] = float(2.0 * integral);
    }
    return t;
}

/// compute_albedo_tables() as glint-bake-tables wrote it: computing it cost every render about
/// 60 ms, on one thread, at its first GGX lookup.
constexpr AlbedoTables baked_albedo_tables = {
#include "render/baked/ggx_albedo.inc"
};

std::vector<float> flatten(const AlbedoTables& t) {
    std::vector<float> out(t.e.values.begin(), t.e.values.end());
    out.insert(out.end(), t.e_schlick.values.begin(), t.e_schlick.values.end());
    out.insert(out.end(), t.e_avg.begin(), t.e_avg.end());
    return out;
}

const AlbedoTables& albedo_tables() {
    return baked_albedo_tables;
}

}  // namespace

BakedTable albedo_table(bool recompute) {
    const std::vector<float> baked = flatten(baked_albedo_tables);
    const std::vector<float> values = recompute ? flatten(compute_albedo_tables()) : baked;
    // The initializer of AlbedoTables: e, e_schlick (each a LookupTable2D), then e_avg.
    const std::size_t n = std::size_t(table_size) * table_size;
    return {"ggx_albedo.inc", values, {n, n, std::size_t(table_size)}};
}

float directional_albedo(float mu, float alpha) {
    return albedo_tables().e.lookup(mu, alpha);
}

float directional_albedo(float mu, float alpha, float f0) {
    const AlbedoTables& t = albedo_tables();
    return f0 * t.e.lookup(mu, alpha) + (1.0f - f0) * t.e_schlick.lookup(mu, alpha);
}

float average_albedo(float alpha) {
    const auto& e_avg = albedo_tables().e_avg;
    const float y = std::clamp(alpha, 0.0f, 1.0f) * float(table_size - 1);
    const int j = std::min(int(y), table_size - 2);
    const float fy = y - float(j);
    return (1.0f - fy) * e_avg[std::size_t(j)] + fy * e_avg[std::size_t(j + 1)];
}

float multiple_scattering(float mu_o, float mu_i, float alpha) {
    // Near alpha = 0 everything is single scattering and 0 / 0 would be noise of the table.
    const float lost_avg = 1.0f - average_albedo(alpha);
    if (!(lost_avg > 1e-4f)) return 0.0f;
    const float lost_o = std::max(0.0f, 1.0f - directional_albedo(mu_o, alpha));
    const float lost_i = std::max(0.0f, 1.0f - directional_albedo(mu_i, alpha));
    return lost_o * lost_i / lost_avg;
}

glm::vec3 multiple_scattering_fresnel(const glm::vec3& f_avg, float e_avg) {
    return f_avg * f_avg * e_avg / (1.0f - f_avg * (1.0f - e_avg));
}

}  // namespace glint::ggx
