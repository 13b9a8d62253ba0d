#include "render/environment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "render/chi_square.h"
#include "render/equirect.h"
#include "render/rng.h"
#include "render/sampling.h"
#include "render/sky.h"

namespace glint {
namespace {

/// A width x height map with every texel set by f(col, row).
template <class F>
RgbaImage make_map(int width, int height, F f) {
    RgbaImage img;
    img.width = width;
    img.height = height;
    img.pixels.resize(std::size_t(width) * height);
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col)
            img.pixels[std::size_t(row) * width + col] = glm::vec4(f(col, row), 1.0f);
    return img;
}

/// A map of pseudo-random colours with some black texels and a few bright ones.
RgbaImage random_map(int width, int height, uint64_t seed) {
    Rng rng(seed, 0, 0, 0);
    return make_map(width, height, [&](int, int) {
        const float pick = rng.next_float();
        const glm::vec3 c(rng.next_float(), rng.next_float(), rng.next_float());
        return pick < 0.2f ? glm::vec3(0.0f) : pick > 0.95f ? 20.0f * c : c;
    });
}

/// d turned by `degrees` about +Y, right-handed (as EnvironmentPlacement::rotate_degrees).
glm::vec3 turn(const glm::vec3& d, float degrees) {
    const float c = std::cos(degrees * pi / 180.0f), s = std::sin(degrees * pi / 180.0f);
    return {c * d.x + s * d.z, d.y, -s * d.x + c * d.z};
}

/// Midpoint quadrature of f over the sphere on an n_theta x n_phi equirectangular grid turned
/// by `degrees` about +Y, with each cell's exact solid angle: exact for functions constant on
/// the cells, such as a map of n_theta x n_phi texels (or a divisor) turned the same way.
template <class F>
double integrate_sphere(F f, float degrees = 0.0f, int n_phi = 1024, int n_theta = 512) {
    double sum = 0;
    for (int i = 0; i < n_theta; ++i) {
        const double solid_angle =
            2.0 * M_PI / n_phi *
            (std::cos(M_PI * i / n_theta) - std::cos(M_PI * (i + 1) / n_theta));
        double row = 0;
        for (int j = 0; j < n_phi; ++j)
            row +=
                f(turn(equirect_to_direction({(j + 0.5f) / n_phi, (i + 0.5f) / n_theta}), degrees));
        sum += row * solid_angle;
    }
    return sum;
}

struct Estimate {
    double mean, standard_error;
};

/// The irradiance on a surface with normal n, by sampling the environment:
/// the mean of eval(wi) cos / pdf with luminance as the scalar.
Estimate irradiance_by_sampling(const Environment& env, const glm::vec3& n, int samples,
                                uint64_t seed = 1) {
    Rng rng(seed, 0, 0, 0);
    double sum = 0, sum2 = 0;
    for (int k = 0; k < samples; ++k) {
        const EnvSample s = env.sample({rng.next_float(), rng.next_float()});
        double v = 0;
        if (s.pdf > 0.0f) {
            const glm::vec3 l = s.radiance;
            v = double(l.r + l.g + l.b) / 3.0 * std::max(0.0f, glm::dot(n, s.wi)) / s.pdf;
        }
        sum += v;
        sum2 += v * v;
    }
    const double mean = sum / samples;
    return {mean, std::sqrt(std::max(0.0, sum2 / samples - mean * mean) / samples)};
}

/// The same irradiance by quadrature of eval over the sphere.
double irradiance_by_quadrature(const Environment& env, const glm::vec3& n) {
    return integrate_sphere([&](const glm::vec3& w) {
        const glm::vec3 l = env.eval(w);
        return double(l.r + l.g + l.b) / 3.0 * std::max(0.0f, glm::dot(n, w));
    });
}

/// A bin count near `target` that is a multiple or a divisor of `texels`, so that bins and
/// texels share their edges.
int aligned(int texels, int target) {
    if (texels >= target) return texels % target == 0 ? target : texels;
    return texels * ((target + texels - 1) / texels);
}

/// The properties every non-black environment must have: pdf integrates to one; sample()
/// returns unit directions whose radiance and density are what eval() and pdf() say there;
/// the samples follow pdf() (a chi-square test); integral() is the integral of eval().
/// `texels` is the map's size (1 x 1 for a constant) and `degrees` its rotation: the quadrature
/// and the chi-square bins follow the texel grid so that their sums are exact.
void check_sampling(const Environment& env, const char* name, glm::ivec2 texels,
                    float degrees = 0.0f) {
    SCOPED_TRACE(name);
    ASSERT_FALSE(env.is_black());
    const int n_phi = aligned(texels.x, 128), n_theta = aligned(texels.y, 64), sub = 8;
    auto integrate = [&](auto f) {
        return integrate_sphere(f, degrees, n_phi * sub, n_theta * sub);
    };
    EXPECT_NEAR(integrate([&](const glm::vec3& w) { return env.pdf(w); }), 1.0, 1e-4);

    const glm::vec3 integral = env.integral();
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(integrate([&](const glm::vec3& w) { return env.eval(w)[c]; }), integral[c],
                    1e-4 * (integral[c] + 1e-3))
            << "channel " << c;

    Rng rng(11, 0, 0, 0);
    int mismatches = 0;
    for (int k = 0; k < 20000; ++k) {
        const EnvSample s = env.sample({rng.next_float(), rng.next_float()});
        ASSERT_GT(s.pdf, 0.0f);
        ASSERT_NEAR(glm::length(s.wi), 1.0f, 1e-5f);
        // A sample exactly on a texel edge may map back to the neighbour; allow a handful.
        const bool same = std::abs(env.pdf(s.wi) - s.pdf) <= 1e-4f * s.pdf &&
                          glm::all(glm::lessThanEqual(glm::abs(env.eval(s.wi) - s.radiance),
                                                      glm::vec3(1e-5f) * (s.radiance + 1.0f)));
        mismatches += !same;
    }
    EXPECT_LE(mismatches, 2);

    // Chi-square: sample counts in the bins of an equirectangular grid of about 128 x 64 (turned
    // with the map; its bins split the texels of small maps and hold whole ones of large maps)
    // against the pdf integrated over each bin on a finer grid.
    constexpr int samples = 400000;
    std::vector<double> expected(n_theta * n_phi, 0.0);
    for (int i = 0; i < n_theta * sub; ++i) {
        const double solid_angle =
            2.0 * M_PI / (n_phi * sub) *
            (std::cos(M_PI * i / (n_theta * sub)) - std::cos(M_PI * (i + 1) / (n_theta * sub)));
        for (int j = 0; j < n_phi * sub; ++j) {
            const glm::vec2 uv((j + 0.5f) / (n_phi * sub), (i + 0.5f) / (n_theta * sub));
            expected[(i / sub) * n_phi + j / sub] +=
                env.pdf(turn(equirect_to_direction(uv), degrees)) * solid_angle * samples;
        }
    }
    std::vector<double> observed(n_theta * n_phi, 0.0);
    for (int k = 0; k < samples; ++k) {
        const glm::vec2 uv = direction_to_equirect(
            turn(env.sample({rng.next_float(), rng.next_float()}).wi, -degrees));
        const int i = std::clamp(int(uv.y * n_theta), 0, n_theta - 1);
        const int j = std::clamp(int(uv.x * n_phi), 0, n_phi - 1);
        observed[i * n_phi + j] += 1.0;
    }
    const ChiSquare c = chi_square(expected, observed);
    if (c.pooled_expected < 5.0) {
        EXPECT_LE(c.pooled_observed, 20.0)
            << "samples where the pdf says there should be almost none";
    }
    if (c.dof == 0) return;  // All samples belong in one bin: the pooled check above covers it.
    EXPECT_LT(c.z(), 5.0) << "chi2 " << c.statistic << " with " << c.dof << " degrees of freedom";
}

TEST(Environment, BlackHasNothingToSample) {
    const Environment black;
    EXPECT_TRUE(black.is_black());
    EXPECT_EQ(black.eval({0, 1, 0}), glm::vec3(0.0f));
    EXPECT_EQ(black.sample({0.3f, 0.6f}).pdf, 0.0f);
    EXPECT_EQ(black.pdf({0, 1, 0}), 0.0f);
    EXPECT_EQ(black.integral(), glm::vec3(0.0f));
    EXPECT_TRUE(Environment(glm::vec3(0.0f)).is_black());
    EXPECT_TRUE(
        Environment::equirect(make_map(4, 2, [](int, int) { return glm::vec3(0); })).is_black());
    EXPECT_TRUE(Environment::equirect(random_map(8, 4, 1), {0.0f, 0.0f}).is_black());
}

TEST(Environment, ConstantIsSampledUniformly) {
    const Environment env(glm::vec3(0.5f, 1.0f, 2.0f));
    EXPECT_EQ(env.eval({3, -4, 0}), glm::vec3(0.5f, 1.0f, 2.0f));
    EXPECT_FLOAT_EQ(env.pdf({0, 0, -7}), 1.0f / (4.0f * pi));
    EXPECT_NEAR(env.integral().g, 4.0f * pi, 1e-5f);
    check_sampling(env, "constant", {1, 1});
}

TEST(Environment, MapsAreSampledByTheirPdf) {
    check_sampling(Environment::equirect(random_map(16, 8, 5)), "random 16x8", {16, 8});
    check_sampling(Environment::equirect(random_map(16, 8, 5), {2.0f, 37.0f}), "rotated 37",
                   {16, 8}, 37.0f);
    check_sampling(Environment::equirect(random_map(5, 7, 9)), "odd 5x7", {5, 7});
    check_sampling(Environment::equirect(random_map(1, 1, 2)), "one texel", {1, 1});
    check_sampling(Environment::equirect(
                       make_map(64, 32, [](int c, int r) { return glm::vec3(c == 40 && r == 3); })),
                   "one lit texel near the pole", {64, 32});
}

TEST(Environment, SkyIsSampledByItsPdf) {
    check_sampling(Environment::equirect(tabulate_sky(SkyModel{}, 256, 128)), "default sky",
                   {256, 128});
    SkyModel low;
    low.sun_elevation_degrees = 3.0f;
    check_sampling(Environment::equirect(tabulate_sky(low, 256, 128), {1.0f, -120.0f}),
                   "low sun, rotated", {256, 128}, -120.0f);
}

TEST(Environment, ConstantIrradianceIsPiTimesRadiance) {
    const Environment env(glm::vec3(2.0f));
    for (const glm::vec3& n : {glm::vec3(0, 1, 0), glm::normalize(glm::vec3(1, -2, 3))}) {
        const Estimate e = irradiance_by_sampling(env, n, 200000);
        EXPECT_LT(e.standard_error, 0.01 * 2.0 * M_PI);
        EXPECT_NEAR(e.mean, 2.0 * M_PI, 4.0 * e.standard_error);
    }
}

TEST(Environment, TwoTexelMapsGiveTheAnalyticIrradiance) {
    // 1 x 2: the upper hemisphere has radiance 3, the lower 1. A surface tilted by alpha from +Y
    // sees the sky's view factor (1 + cos alpha) / 2 of its hemisphere.
    const Environment up_down = Environment::equirect(
        make_map(1, 2, [](int, int row) { return glm::vec3(row == 0 ? 3.0f : 1.0f); }));
    for (float alpha_deg : {0.0f, 60.0f, 90.0f, 150.0f}) {
        const float alpha = alpha_deg * pi / 180.0f;
        const glm::vec3 n(std::sin(alpha), std::cos(alpha), 0.0f);
        const double exact =
            M_PI * (3.0 * (1 + std::cos(alpha)) / 2 + 1.0 * (1 - std::cos(alpha)) / 2);
        const Estimate e = irradiance_by_sampling(up_down, n, 100000);
        EXPECT_LT(e.standard_error, 0.01 * exact);
        EXPECT_NEAR(e.mean, exact, 4.0 * e.standard_error + 1e-4 * exact) << "alpha " << alpha_deg;
    }
    // 2 x 1: the left texel (u < 1/2) is the -Z half with radiance 4, the right one +Z with 0.5.
    const auto halves =
        make_map(2, 1, [](int col, int) { return glm::vec3(col == 0 ? 4.0f : 0.5f); });
    const Environment left_right = Environment::equirect(halves);
    const struct {
        glm::vec3 n;
        double exact;
    } cases[] = {{{0, 0, -1}, M_PI * 4.0},
                 {{0, 0, 1}, M_PI * 0.5},
                 {{1, 0, 0}, M_PI * 2.25},
                 {{0, -1, 0}, M_PI * 2.25}};
    for (const auto& c : cases) {
        const Estimate e = irradiance_by_sampling(left_right, c.n, 100000);
        EXPECT_NEAR(e.mean, c.exact, 4.0 * e.standard_error + 1e-4 * c.exact);
    }
    // Turned by 90 degrees, the -Z half moves to -X.
    const Environment turned = Environment::equirect(halves, {1.0f, 90.0f});
    for (const auto& c :
         {std::pair(glm::vec3(-1, 0, 0), M_PI * 4.0), std::pair(glm::vec3(1, 0, 0), M_PI * 0.5)}) {
        const Estimate e = irradiance_by_sampling(turned, c.first, 100000);
        EXPECT_NEAR(e.mean, c.second, 4.0 * e.standard_error + 1e-4 * c.second);
    }
}

TEST(Environment, SamplingAndQuadratureAgreeOnIrradianceUnderTheSky) {
    const Environment sky = Environment::equirect(tabulate_sky(SkyModel{}, 512, 256));
    for (const glm::vec3& n :
         {glm::vec3(0, 1, 0), sun_direction(SkyModel{}), glm::vec3(0, 0, -1)}) {
        const double exact = irradiance_by_quadrature(sky, n);
        const Estimate e = irradiance_by_sampling(sky, n, 200000);
        EXPECT_LT(e.standard_error, 0.02 * exact);
        // The quadrature grid resolves the sun disc only to a few percent.
        EXPECT_NEAR(e.mean, exact, 4.0 * e.standard_error + 0.02 * exact);
    }
}

TEST(Environment, TexelsFaceTheDocumentedDirections) {
    // The texel just right of and below each axis crossing on a 64 x 32 map (so the axis
    // direction itself, on a texel corner, is not ambiguous): u = 1/4 is -Z, 1/2 is +X, 3/4 is
    // +Z, row 0 is +Y.
    const glm::vec3 minus_z(1, 0, 0), plus_x(0, 1, 0), plus_z(0, 0, 1), up(1, 1, 0);
    const Environment env = Environment::equirect(make_map(64, 32, [&](int c, int r) {
        if (r == 16 && c == 16) return minus_z;
        if (r == 16 && c == 32) return plus_x;
        if (r == 16 && c == 48) return plus_z;
        if (r == 0) return up;
        return glm::vec3(0.0f);
    }));
    const float e = 0.02f;  // Less than a texel (pi / 32 ~ 0.1 rad).
    EXPECT_EQ(env.eval({e, -e, -1}), minus_z);
    EXPECT_EQ(env.eval({1, -e, e}), plus_x);
    EXPECT_EQ(env.eval({-e, -e, 1}), plus_z);
    EXPECT_EQ(env.eval({0, 1, 0}), up);
    EXPECT_EQ(env.eval({-e, 0, -1}), glm::vec3(0.0f));  // Left of the seam.
    EXPECT_EQ(env.eval({-1, 0, 0}), glm::vec3(0.0f));
    EXPECT_EQ(env.eval({0, -1, 0}), glm::vec3(0.0f));
    // Not unit length: only the direction counts.
    EXPECT_EQ(env.eval({10 * e, -10 * e, -10}), minus_z);
    // A zero or NaN direction gives some texel, not a crash.
    (void)env.eval(glm::vec3(0.0f));
    (void)env.pdf(glm::vec3(std::nanf("")));

    // The direction <-> image mapping itself.
    EXPECT_NEAR(direction_to_equirect({0, 0, -1}).x, 0.25f, 1e-6f);
    EXPECT_NEAR(direction_to_equirect({1, 0, 0}).x, 0.5f, 1e-6f);
    EXPECT_NEAR(direction_to_equirect({0, 0, 1}).x, 0.75f, 1e-6f);
    EXPECT_NEAR(direction_to_equirect({0, 1, 0}).y, 0.0f, 1e-6f);
    EXPECT_NEAR(direction_to_equirect({1, 0, 0}).y, 0.5f, 1e-6f);
    for (glm::vec2 uv : {glm::vec2(0.1f, 0.2f), glm::vec2(0.8f, 0.9f), glm::vec2(0.5f, 0.5f)}) {
        const glm::vec2 back = direction_to_equirect(equirect_to_direction(uv));
        EXPECT_NEAR(back.x, uv.x, 1e-6f);
        EXPECT_NEAR(back.y, uv.y, 1e-6f);
    }
}

TEST(Environment, RotationTurnsTheMapRightHandedAboutUp) {
    // One bright texel just below the horizon towards -Z.
    const RgbaImage map =
        make_map(64, 32, [](int c, int r) { return glm::vec3(r == 16 && c == 16 ? 50.0f : 0.0f); });
    const float e = 0.02f;
    const Environment turned = Environment::equirect(map, {1.0f, 90.0f});
    // +90 degrees about +Y takes -Z to -X (and +X to -Z).
    EXPECT_EQ(turned.eval({-1, -e, -e}), glm::vec3(50.0f));
    EXPECT_EQ(turned.eval({e, -e, -1}), glm::vec3(0.0f));
    const Environment back = Environment::equirect(map, {1.0f, -90.0f});
    EXPECT_EQ(back.eval({1, -e, e}), glm::vec3(50.0f));
    // Every sample goes to the bright texel, now around -X, with a matching pdf.
    Rng rng(4, 0, 0, 0);
    for (int k = 0; k < 1000; ++k) {
        const EnvSample s = turned.sample({rng.next_float(), rng.next_float()});
        ASSERT_GT(glm::dot(s.wi, glm::vec3(-1, 0, 0)), std::cos(0.15f));
        ASSERT_EQ(s.radiance, glm::vec3(50.0f));
        ASSERT_NEAR(turned.pdf(s.wi), s.pdf, 1e-4f * s.pdf);
    }
    // A whole turn changes nothing.
    const Environment full = Environment::equirect(map, {1.0f, 360.0f});
    EXPECT_EQ(full.eval({e, -e, -1}), glm::vec3(50.0f));
}

TEST(Environment, IntensityScalesRadianceButNotTheDistribution) {
    const RgbaImage map = random_map(16, 8, 3);
    const Environment one = Environment::equirect(map, {1.0f, 20.0f});
    const Environment three = Environment::equirect(map, {3.0f, 20.0f});
    Rng rng(2, 0, 0, 0);
    for (int k = 0; k < 100; ++k) {
        const glm::vec2 u(rng.next_float(), rng.next_float());
        const EnvSample a = one.sample(u), b = three.sample(u);
        EXPECT_NEAR(glm::length(a.wi - b.wi), 0.0f, 1e-5f);
        EXPECT_NEAR(a.pdf, b.pdf, 1e-5f * a.pdf);
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(b.radiance[c], 3.0f * a.radiance[c]);
    }
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(three.integral()[c], 3.0f * one.integral()[c], 1e-4f * three.integral()[c]);
}

TEST(Environment, BadTexelsAreBlack) {
    const float nan = std::nanf(""), inf = INFINITY;
    const Environment env = Environment::equirect(make_map(4, 2, [&](int c, int) {
        return c == 0 ? glm::vec3(nan, 1, 1) : c == 1 ? glm::vec3(-5, inf, 1) : glm::vec3(1);
    }));
    const glm::vec3 first = env.eval(equirect_to_direction({0.125f, 0.25f}));
    EXPECT_EQ(first, glm::vec3(0, 1, 1));
    EXPECT_EQ(env.eval(equirect_to_direction({0.375f, 0.25f})), glm::vec3(0, 0, 1));
    EXPECT_TRUE(std::isfinite(env.integral().g));
    check_sampling(env, "bad texels", {4, 2});
}

TEST(Environment, CopiesShareTheMap) {
    const Environment a = Environment::equirect(random_map(8, 4, 6));
    const Environment b = a;  // What the integrators keep.
    for (float x : {-1.0f, 0.3f, 0.9f}) EXPECT_EQ(a.eval({x, 0.2f, 1}), b.eval({x, 0.2f, 1}));
    EXPECT_EQ(a.sample({0.4f, 0.7f}).wi, b.sample({0.4f, 0.7f}).wi);
}

}  // namespace
}  // namespace glint
