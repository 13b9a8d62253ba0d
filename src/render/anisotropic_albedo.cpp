// The directional albedo of anisotropic GGX, tabulated: unlike the isotropic one it depends on
// the azimuth of wo, and no isotropic width reproduces it (at normal incidence, where it cannot
// depend on the azimuth, the width of equal Lambda still would).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <vector>

#include "render/microfacet.h"
#include "render/sampling.h"

namespace glint::ggx {
namespace {

// The grid: cos(theta) and both widths over [0, 1], the azimuth over [0, pi/2]. E is even in
// the azimuth about both axes (the lobe is mirror-symmetric about each), so a quarter turn holds
// every direction.
constexpr int mu_steps = 16, phi_steps = 9, alpha_steps = 16;

float coordinate(int i, int steps) {
    return float(i) / float(steps - 1);
}

/// Where x in [0, 1] falls on a grid of `steps`: the lower index and the fraction past it.
struct Cell {
    int i;
    float f;
};
Cell cell(float x, int steps) {
    const float g = std::clamp(x, 0.0f, 1.0f) * float(steps - 1);
    const int i = std::min(int(g), steps - 2);
    return {i, g - float(i)};
}

/// E(mu, phi, alpha_x, alpha_y), by stratified visible-normal sampling as the isotropic table
/// is (each sample weighs G2 / G1(wo)), and E_avg per pair of widths. Only alpha_x >= alpha_y is
/// integrated: swapping the axes turns the azimuth phi into pi/2 - phi, which fills the rest.
struct AnisotropicAlbedoTable {
    std::vector<float> e =
        std::vector<float>(std::size_t(mu_steps * phi_steps) * alpha_steps * alpha_steps);
    std::vector<float> e_avg = std::vector<float>(std::size_t(alpha_steps * alpha_steps));

    static std::size_t index(int m, int p, int ax, int ay) {
        return ((std::size_t(ay) * alpha_steps + std::size_t(ax)) * phi_steps + std::size_t(p)) *
                   mu_steps +
               std::size_t(m);
    }

    AnisotropicAlbedoTable() {
        constexpr int strata = 16;  // 16 x 16 stratified samples per entry.
        for (int ay = 0; ay < alpha_steps; ++ay)
            for (int ax = ay; ax < alpha_steps; ++ax) {
                const glm::vec2 alpha(std::max(1e-3f, coordinate(ax, alpha_steps)),
                                      std::max(1e-3f, coordinate(ay, alpha_steps)));
                for (int p = 0; p < phi_steps; ++p)
                    for (int m = 0; m < mu_steps; ++m) {
                        const float mu = std::max(1e-3f, coordinate(m, mu_steps));
                        const float phi = 0.5f * pi * coordinate(p, phi_steps);
                        const float s = std::sqrt(1.0f - mu * mu);
                        const glm::vec3 wo(s * std::cos(phi), s * std::sin(phi), mu);
                        double sum = 0.0;
                        for (int a = 0; a < strata; ++a)
                            for (int b = 0; b < strata; ++b) {
                                const glm::vec2 u((float(a) + 0.5f) / strata,
                                                  (float(b) + 0.5f) / strata);
                                const glm::vec3 h = sample_visible_normal(wo, alpha, u);
                                const glm::vec3 wi = -glm::reflect(wo, h);
                                if (wi.z <= 0.0f) continue;
                                sum += masking_shadowing(wo, wi, alpha) / masking(wo, alpha);
                            }
                        const float value = float(sum / double(strata * strata));
                        e[index(m, p, ax, ay)] = value;
                        e[index(m, phi_steps - 1 - p, ay, ax)] = value;
                    }
            }
        for (int ay = 0; ay < alpha_steps; ++ay)
            for (int ax = 0; ax < alpha_steps; ++ax)
                e_avg[std::size_t(ay * alpha_steps + ax)] = average(ax, ay);
    }

    /// 2 times the integral of E(mu) mu over [0, 1], one linear segment at a time (as lookup()
    /// interpolates), averaged over the azimuth by the trapezoid rule.
    float average(int ax, int ay) const {
        double sum = 0.0;
        for (int p = 0; p < phi_steps; ++p) {
            double integral = 0.0;
            for (int m = 0; m + 1 < mu_steps; ++m) {
                const double a = coordinate(m, mu_steps), b = coordinate(m + 1, mu_steps);
                integral += (b - a) *
                            (e[index(m, p, ax, ay)] * (2.0 * a + b) +
                             e[index(m + 1, p, ax, ay)] * (a + 2.0 * b)) /
                            6.0;
            }
            sum += (p == 0 || p == phi_steps - 1 ? 0.5 : 1.0) * 2.0 * integral;
        }
        return float(sum / double(phi_steps - 1));
    }

    float lookup(float mu, float phi_fraction, glm::vec2 alpha) const {
        const Cell m = cell(mu, mu_steps), p = cell(phi_fraction, phi_steps);
        const Cell x = cell(alpha.x, alpha_steps), y = cell(alpha.y, alpha_steps);
        float result = 0.0f;
        for (int k = 0; k < 16; ++k) {  // The 16 corners of the enclosing cell.
            const int dm = k & 1, dp = (k >> 1) & 1, dx = (k >> 2) & 1, dy = k >> 3;
            const float w = (dm ? m.f : 1.0f - m.f) * (dp ? p.f : 1.0f - p.f) *
                            (dx ? x.f : 1.0f - x.f) * (dy ? y.f : 1.0f - y.f);
            result += w * e[index(m.i + dm, p.i + dp, x.i + dx, y.i + dy)];
        }
        return result;
    }

    float average_lookup(glm::vec2 alpha) const {
        const Cell x = cell(alpha.x, alpha_steps), y = cell(alpha.y, alpha_steps);
        const auto at = [&](int i, int j) { return e_avg[std::size_t(j * alpha_steps + i)]; };
        return (1.0f - y.f) * ((1.0f - x.f) * at(x.i, y.i) + x.f * at(x.i + 1, y.i)) +
               y.f * ((1.0f - x.f) * at(x.i, y.i + 1) + x.f * at(x.i + 1, y.i + 1));
    }
};

const AnisotropicAlbedoTable& anisotropic_table() {
    static const AnisotropicAlbedoTable table;  // Built on first use; C++ makes that thread-safe.
    return table;
}

}  // namespace

float directional_albedo(const glm::vec3& wo, glm::vec2 alpha) {
    if (alpha.x == alpha.y) return directional_albedo(wo.z, alpha.x);
    // The azimuth folded into the first quadrant, as a fraction of the quarter turn.
    const float phi = std::atan2(std::abs(wo.y), std::abs(wo.x)) / (0.5f * pi);
    return anisotropic_table().lookup(wo.z, phi, alpha);
}

float average_albedo(glm::vec2 alpha) {
    if (alpha.x == alpha.y) return average_albedo(alpha.x);
    return anisotropic_table().average_lookup(alpha);
}

float multiple_scattering(const glm::vec3& wo, const glm::vec3& wi, glm::vec2 alpha) {
    if (alpha.x == alpha.y) return multiple_scattering(wo.z, wi.z, alpha.x);
    const float lost_avg = 1.0f - average_albedo(alpha);
    if (!(lost_avg > 1e-4f)) return 0.0f;
    const float lost_o = std::max(0.0f, 1.0f - directional_albedo(wo, alpha));
    const float lost_i = std::max(0.0f, 1.0f - directional_albedo(wi, alpha));
    return lost_o * lost_i / lost_avg;
}

}  // namespace glint::ggx
