#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <vector>

#include "render/chi_square.h"
#include "render/microfacet.h"
#include "render/rng.h"
#include "render/sampling.h"

namespace glint {
namespace {

/// GGX widths (along +X, along +Y) from nearly isotropic to strongly anisotropic either way.
const std::vector<glm::vec2> widths = {{0.3f, 0.3f}, {0.05f, 0.8f},  {0.8f, 0.05f},
                                       {0.2f, 0.6f}, {0.05f, 0.05f}, {1.0f, 0.5f}};

glm::vec3 direction(float theta, float phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

/// Midpoint rule for the integral of f(h) over the upper hemisphere, in (theta, phi) with
/// sin(theta) dtheta dphi. 2400 x 1200 cells put a cell of 6.5e-4 rad against the narrowest
/// lobe here (alpha 0.05, a width of about 0.05 rad): the rule's error is then of order
/// (6.5e-4 / 0.05)^2 / 24 ~ 1e-5 relative (1.4e-5 measured at alpha 0.05, under 1e-6 from
/// alpha 0.2 up), and the tolerances of 1e-4 below leave room for no more than that.
double integrate_hemisphere(const std::function<double(const glm::vec3&)>& f) {
    constexpr int n_theta = 2400, n_phi = 1200;
    const double d_theta = 0.5 * M_PI / n_theta, d_phi = 2.0 * M_PI / n_phi;
    double sum = 0.0;
    for (int i = 0; i < n_theta; ++i) {
        const double theta = (i + 0.5) * d_theta;
        double ring = 0.0;
        for (int j = 0; j < n_phi; ++j)
            ring += f(direction(float(theta), float((j + 0.5) * d_phi)));
        sum += ring * std::sin(theta);
    }
    return sum * d_theta * d_phi;
}

/// View directions: near the normal, oblique and grazing, along, across and between the axes.
const std::vector<glm::vec3> views = {direction(0.1f, 0.4f), direction(1.0f, 0.0f),
                                      direction(1.0f, 0.5f * pi), direction(1.2f, 2.3f),
                                      direction(1.45f, 0.8f)};

TEST(AnisotropicGgx, DistributionIsNormalised) {
    // The projected areas of the microfacets sum to the macrosurface's: integral of D h.z = 1.
    for (const glm::vec2 a : widths) {
        const double area = integrate_hemisphere(
            [&](const glm::vec3& h) { return double(ggx::distribution(h, a)) * h.z; });
        EXPECT_NEAR(area, 1.0, 1e-4) << "alpha " << a.x << ", " << a.y;
    }
}

TEST(AnisotropicGgx, MaskingMatchesTheVisibleProjectedArea) {
    // Smith's G1 is defined by integral of G1(wo) max(0, wo.h) D(h) dh = wo.z: the microfacets'
    // area seen from wo, times the fraction of it not masked, is the macrosurface's. This ties
    // Lambda to D independently of how either is written.
    for (const glm::vec2 a : widths)
        for (const glm::vec3& wo : views) {
            const double seen = integrate_hemisphere([&](const glm::vec3& h) {
                return double(std::max(0.0f, glm::dot(wo, h))) * ggx::distribution(h, a);
            });
            EXPECT_NEAR(ggx::masking(wo, a) * seen / wo.z, 1.0, 1e-4)
                << "alpha " << a.x << ", " << a.y << ", wo.z " << wo.z;
        }
}

TEST(AnisotropicGgx, VisibleNormalDensityIntegratesToOne) {
    for (const glm::vec2 a : widths)
        for (const glm::vec3& wo : views) {
            const double total = integrate_hemisphere(
                [&](const glm::vec3& h) { return double(ggx::pdf_visible_normal(wo, h, a)); });
            EXPECT_NEAR(total, 1.0, 1e-4) << "alpha " << a.x << ", " << a.y << ", wo.z " << wo.z;
        }
}

/// Histogram bins for microfacet normals h: h is unstretched to the alpha = 1 configuration,
/// s = normalize(h.x / ax, h.y / ay, h.z), where the visible normals spread over the whole
/// hemisphere, and binned there by azimuth and cos(theta), so that even a 0.05-wide lobe fills
/// all the bins.
constexpr int bins_phi = 16, bins_z = 8;
int bin_of(const glm::vec3& h, glm::vec2 a) {
    const glm::vec3 s = glm::normalize(glm::vec3(h.x / a.x, h.y / a.y, h.z));
    const float phi = std::atan2(s.y, s.x) + pi;  // In [0, 2 pi].
    const int i = std::min(bins_phi - 1, int(phi / (2.0f * pi) * bins_phi));
    const int j = std::min(bins_z - 1, int(std::max(0.0f, s.z) * bins_z));
    return j * bins_phi + i;
}

/// The probability that pdf_visible_normal() puts in each bin, integrated over the bin in the
/// unstretched directions s, where bins are rectangles in (phi, cos theta): h = normalize(M s)
/// with M = diag(ax, ay, 1) has the Jacobian d omega_h / d omega_s = ax ay / |M s|^3. A 40 x 40
/// midpoint rule per bin is far finer than the pdf varies in s.
std::vector<double> bin_probabilities(const glm::vec3& wo, glm::vec2 a) {
    constexpr int sub = 40;
    constexpr int n_z = bins_z * sub, n_phi = bins_phi * sub;
    const double d_z = 1.0 / n_z, d_phi = 2.0 * M_PI / n_phi;
    std::vector<double> p(bins_phi * bins_z, 0.0);
    for (int i = 0; i < n_z; ++i)
        for (int j = 0; j < n_phi; ++j) {
            const double z = (i + 0.5) * d_z, phi = (j + 0.5) * d_phi - M_PI;
            const double r = std::sqrt(1.0 - z * z);
            const glm::dvec3 m(a.x * r * std::cos(phi), a.y * r * std::sin(phi), z);
            const double length = glm::length(m);
            const glm::vec3 h(m / length);
            const double jacobian = double(a.x) * a.y / (length * length * length);
            p[std::size_t((i / sub) * bins_phi + j / sub)] +=
                double(ggx::pdf_visible_normal(wo, h, a)) * jacobian * d_z * d_phi;
        }
    return p;
}

TEST(AnisotropicGgx, SampledNormalsFollowTheirDensity) {
    // Pearson's chi-square between a histogram of sample_visible_normal() and the bin masses
    // its pdf predicts, judged at z < 5 (p < 3e-7 if they agree; the fixed seed makes the
    // outcome the same every run). A sampler off by 3 % in one bin of 1/128 adds about
    // 0.03^2 * 400000 / 128 = 2.8 to a statistic of about 127; an error spread over tens of bins,
    // as a wrong stretch makes, adds hundreds.
    constexpr int n = 400000;
    int case_index = 0;
    for (const glm::vec2 a : widths)
        for (const glm::vec3& wo : {views[0], views[3], views[4]}) {
            std::vector<double> expected = bin_probabilities(wo, a);
            double total = 0.0;
            for (double& e : expected) {
                total += e;
                e *= n;
            }
            EXPECT_NEAR(total, 1.0, 1e-4) << "alpha " << a.x << ", " << a.y;
            std::vector<double> observed(expected.size(), 0.0);
            Rng rng(2024, 16, 3, uint32_t(case_index++));
            for (int k = 0; k < n; ++k) {
                const glm::vec3 h =
                    ggx::sample_visible_normal(wo, a, {rng.next_float(), rng.next_float()});
                ASSERT_GE(h.z, 0.0f);
                ASSERT_GE(glm::dot(wo, h), -1e-6f) << "sampled a normal facing away from wo";
                observed[std::size_t(bin_of(h, a))] += 1.0;
            }
            const ChiSquare c = chi_square(expected, observed);
            if (c.pooled_expected < 5.0) {
                EXPECT_LE(c.pooled_observed, 20.0);
            }
            EXPECT_GT(c.dof, 60);
            EXPECT_LT(c.z(), 5.0) << "chi2 " << c.statistic << " with " << c.dof << " dof, "
                                  << "alpha " << a.x << ", " << a.y << ", wo.z " << wo.z;
        }
}

/// The isotropic closed forms, in double, written with tan^2(theta) = (x^2 + y^2) / z^2 as pbrt
/// writes them: as a reference they must not share the float code under test.
double reference_distribution(const glm::vec3& h, double a) {
    const double z2 = double(h.z) * h.z;
    const double tan2 = (double(h.x) * h.x + double(h.y) * h.y) / z2;
    const double e = 1.0 + tan2 / (a * a);
    return 1.0 / (M_PI * a * a * z2 * z2 * e * e);
}

double reference_lambda(const glm::vec3& w, double a) {
    const double tan2 = (double(w.x) * w.x + double(w.y) * w.y) / (double(w.z) * w.z);
    return 0.5 * (std::sqrt(1.0 + a * a * tan2) - 1.0);
}

TEST(AnisotropicGgx, EqualWidthsAreTheIsotropicDistribution) {
    // 1e-6 relative is a few float roundings: D, G1, G2 and the pdf are each a handful of
    // well-conditioned operations. Lambda itself is compared relative to 1 + Lambda, the
    // quantity G uses, since sqrt(1 + x) - 1 loses digits in float as x goes to 0.
    const float alphas[] = {1e-3f, 0.01f, 0.05f, 0.1f, 0.3f, 0.5f, 0.8f, 1.0f};
    const auto relative = [](double value, double reference) {
        return std::abs(value - reference) / std::abs(reference);
    };
    for (const float alpha : alphas) {
        const glm::vec2 a(alpha);
        for (int i = 0; i < 24; ++i)
            for (int j = 0; j < 12; ++j) {
                const glm::vec3 w = direction(1.55f * float(i) / 23.0f, 0.52f * float(j));
                const glm::vec3 wi = direction(1.5f * float(23 - i) / 23.0f, 0.3f + 0.7f * j);
                const glm::vec3 h = glm::normalize(w + glm::vec3(0.0f, 0.0f, 0.7f));
                EXPECT_LT(relative(ggx::distribution(w, a), reference_distribution(w, alpha)),
                          1e-6);
                EXPECT_LT(relative(ggx::distribution(h, a), reference_distribution(h, alpha)),
                          1e-6);
                const double l_o = reference_lambda(w, alpha), l_i = reference_lambda(wi, alpha);
                EXPECT_LT(relative(1.0 + ggx::lambda(w, a), 1.0 + l_o), 1e-6);
                EXPECT_LT(relative(ggx::masking(w, a), 1.0 / (1.0 + l_o)), 1e-6);
                EXPECT_LT(relative(ggx::masking_shadowing(w, wi, a), 1.0 / (1.0 + l_o + l_i)),
                          1e-6);
                if (w.z > 0.0f) {
                    const double pdf = 1.0 / (1.0 + l_o) * std::max(0.0f, glm::dot(w, h)) *
                                       reference_distribution(h, alpha) / w.z;
                    EXPECT_LT(relative(ggx::pdf_visible_normal(w, h, a), pdf), 1e-6);
                }
                // The isotropic overloads are the anisotropic ones, bit for bit.
                EXPECT_EQ(ggx::distribution(h, alpha), ggx::distribution(h, a));
                EXPECT_EQ(ggx::masking_shadowing(w, wi, alpha), ggx::masking_shadowing(w, wi, a));
                const glm::vec2 u(float(i) / 24.0f, float(j) / 12.0f);
                EXPECT_EQ(ggx::sample_visible_normal(w, alpha, u),
                          ggx::sample_visible_normal(w, a, u));
            }
    }
}

TEST(AnisotropicGgx, WidthsActAlongTheirOwnAxes) {
    // Swapping the widths is turning the frame by a right angle: D and Lambda at (x, y) with
    // (ax, ay) are those at (y, -x) with (ay, ax) up to rounding; the lobe is wide along the
    // axis with the larger alpha.
    const glm::vec2 a(0.05f, 0.8f), swapped(a.y, a.x);
    for (const glm::vec3& w : views) {
        const glm::vec3 turned(w.y, -w.x, w.z);
        EXPECT_NEAR(ggx::distribution(w, a) / ggx::distribution(turned, swapped), 1.0, 1e-6);
        EXPECT_NEAR(ggx::lambda(w, a) - ggx::lambda(turned, swapped), 0.0, 1e-6);
    }
    const glm::vec3 tilted_along_x = direction(0.3f, 0.0f),
                    tilted_along_y = direction(0.3f, 0.5f * pi);
    EXPECT_LT(ggx::distribution(tilted_along_x, a), 1e-2f * ggx::distribution(tilted_along_y, a));
    EXPECT_GT(ggx::masking(direction(1.3f, 0.0f), a), ggx::masking(direction(1.3f, 0.5f * pi), a));
}

}  // namespace
}  // namespace glint
