// What the renderer writes into the film beyond the colour: the variance and sample-count AOVs,
// the transparent background, per-sample clamping, reconstruction filters, adaptive sampling
// and time budgets, against a synthetic integrator whose per-sample distribution is known.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/renderer.h"
#include "render/sampling.h"

namespace glint {
namespace {

constexpr int width = 16, height = 10;
constexpr float flat_radiance = 0.5f, sky_radiance = 0.7f;

/// Which pixel a film position lies in, and what that pixel shows:
///   row 0: sky (every ray escapes with radiance sky_radiance);
///   row 1: a vertical edge through the pixel centres: hit on the left half only;
///   x < width / 2 below: a flat surface of radiance flat_radiance;
///   the rest: noise, radiance (2u, u, 0) with u uniform in [0, 1) from the sample's stream.
/// The orthographic camera below maps film (fx, fy) to ray origin (fx - w/2, h/2 - fy).
class SyntheticIntegrator final : public Integrator {
  public:
    SampleResult li(const Ray& ray, Sampler& sampler) const override {
        const float fx = ray.origin.x + 0.5f * width, fy = 0.5f * height - ray.origin.y;
        const int x = int(std::floor(fx)), y = int(std::floor(fy));
        SampleResult r;
        r.rays = 1;
        r.position = {fx, fy, 3.0f};
        r.depth = 3.0f;
        r.hit = y != 0 && (y != 1 || fx - float(x) < 0.5f);
        if (!r.hit) {
            r.radiance = glm::vec3(sky_radiance);
            r.depth = std::numeric_limits<float>::infinity();
        } else if (x < width / 2) {
            r.radiance = glm::vec3(flat_radiance);
        } else {
            const float u = sampler.get_1d(0);
            r.radiance = {2.0f * u, u, 0.0f};
        }
        r.albedo = r.hit ? glm::vec3(0.25f) : glm::vec3(0.0f);
        return r;
    }
};

bool noisy(int x, int y) {
    return y >= 2 && x >= width / 2;
}

Camera test_camera() {
    CameraSpec spec;
    spec.projection = Projection::orthographic;
    spec.xmag = 0.5f * width;
    spec.ymag = 0.5f * height;
    return Camera(spec, width, height);
}

RenderOptions options(int spp) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.spp = spp;
    o.threads = 1;
    o.tile_size = 6;
    o.seed = 3;
    return o;
}

Film render_synthetic(const RenderOptions& o, RenderStats* stats = nullptr) {
    const SyntheticIntegrator integrator;
    return render(test_camera(), integrator, o, stats);
}

TEST(FilmRender, VarianceAovIsTheVarianceOfThePixelMean) {
    const int spp = 64;
    const Film film = render_synthetic(options(spp));
    double mean_variance = 0.0;
    int noisy_pixels = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            SCOPED_TRACE(::testing::Message() << "pixel " << x << ", " << y);
            const FilmPixel& p = film.at(x, y);
            EXPECT_EQ(p.samples, uint32_t(spp));
            if (!noisy(x, y)) {
                if (y != 1) {
                    EXPECT_EQ(p.variance, glm::vec3(0.0f));  // Constant radiance.
                }
                continue;
            }
            // The same stream values, two-pass: unbiased sample variance / n.
            double sum = 0.0, sum_sq = 0.0;
            for (int s = 0; s < spp; ++s) {
                Sampler sampler(3, uint32_t(x), uint32_t(y), uint32_t(s));
                const double v = 2.0 * sampler.get_1d(0);
                sum += v;
                sum_sq += v * v;
            }
            const double mean = sum / spp;
            const double expected = (sum_sq - spp * mean * mean) / (spp - 1) / spp;
            EXPECT_NEAR(p.variance.r, expected, 1e-6 * expected);
            EXPECT_NEAR(p.variance.g, expected / 4, 1e-6 * expected);
            EXPECT_EQ(p.variance.b, 0.0f);
            EXPECT_NEAR(p.rgb.r, mean, 1e-5);
            mean_variance += p.variance.r;
            ++noisy_pixels;
        }
    // 2u has variance 4/12; over many pixels the estimate averages to that over spp.
    EXPECT_NEAR(mean_variance / noisy_pixels, 4.0 / 12.0 / spp, 0.1 * 4.0 / 12.0 / spp);
}

TEST(FilmRender, PositionAndDepthComeFromTheCentreSample) {
    const Film film = render_synthetic(options(8));
    EXPECT_EQ(film.at(5, 4).position, glm::vec3(5.5f, 4.5f, 3.0f));
    EXPECT_EQ(film.at(5, 4).depth, 3.0f);
    EXPECT_TRUE(std::isinf(film.at(5, 0).depth));
}

TEST(FilmRender, OpaqueByDefaultTransparentOnRequest) {
    RenderOptions o = options(16);
    const Film opaque = render_synthetic(o);
    EXPECT_FLOAT_EQ(opaque.at(3, 0).rgb.g, sky_radiance);
    EXPECT_EQ(opaque.at(3, 0).alpha, 1.0f);
    EXPECT_EQ(opaque.at(3, 1).alpha, 1.0f);

    o.transparent = true;
    const Film film = render_synthetic(o);
    EXPECT_EQ(film.at(3, 0).rgb, glm::vec3(0.0f));  // Escaped rays: radiance 0, alpha 0.
    EXPECT_EQ(film.at(3, 0).alpha, 0.0f);
    EXPECT_EQ(film.at(3, 5).alpha, 1.0f);
    EXPECT_EQ(film.at(3, 5).rgb, glm::vec3(flat_radiance));
    // Half covered: alpha near 1/2 and the colour premultiplied by it.
    const FilmPixel& edge = film.at(3, 1);
    EXPECT_NEAR(edge.alpha, 0.5f, 0.1f);
    EXPECT_GT(edge.alpha, 0.0f);
    EXPECT_NEAR(edge.rgb.r, flat_radiance * edge.alpha, 1e-6f);
}

TEST(FilmRender, ClampScalesEachSampleToTheLimit) {
    RenderOptions o = options(64);
    o.max_sample_value = 1.0f;
    const Film film = render_synthetic(o);
    double mean = 0.0;
    int n = 0;
    for (int y = 2; y < height; ++y)
        for (int x = width / 2; x < width; ++x) {
            const FilmPixel& p = film.at(x, y);
            EXPECT_LE(p.rgb.r, 1.0f);
            EXPECT_NEAR(p.rgb.g / p.rgb.r, 0.5f, 1e-5f);  // Scaled, not clipped: hue kept.
            mean += p.rgb.r;
            ++n;
        }
    EXPECT_NEAR(mean / n, 0.75, 0.02);  // E[min(2u, 1)] = 3/4 instead of 1: clamping biases.
}

TEST(FilmRender, BoxFilterGivesThePlainAverageBitForBit) {
    const int spp = 12;
    const Film film = render_synthetic(options(spp));
    const SyntheticIntegrator integrator;
    const Camera camera = test_camera();
    for (auto [x, y] : {std::pair{12, 6}, std::pair{3, 1}, std::pair{15, 9}}) {
        glm::vec3 sum(0.0f);
        for (int s = 0; s < spp; ++s) {
            Sampler sampler(3, uint32_t(x), uint32_t(y), uint32_t(s));
            const glm::vec2 f = glm::vec2(float(x), float(y)) + sampler.pixel_2d();
            sum += integrator.li(camera.generate_ray(f), sampler).radiance;
        }
        EXPECT_EQ(film.at(x, y).rgb, sum / float(spp));
    }
}

TEST(FilmRender, AovsComeFromThePixelCentreAndSamplesCoverThePixel) {
    const int spp = 16;
    for (FilterKind k : {FilterKind::box, FilterKind::mitchell}) {
        RenderOptions o = options(spp);
        o.filter = k;
        const Film film = render_synthetic(o);
        for (auto [x, y] : {std::pair{12, 6}, std::pair{3, 1}, std::pair{15, 9}}) {
            // The synthetic integrator's position is the film point its ray went through (up
            // to the rounding of the camera's map and back).
            const glm::vec3 p = film.at(x, y).position;
            EXPECT_NEAR(p.x, float(x) + 0.5f, 1e-5f);
            EXPECT_NEAR(p.y, float(y) + 0.5f, 1e-5f);
        }
    }
    // The samples themselves: one in each of the 16 columns and 16 rows of the pixel.
    for (auto [x, y] : {std::pair{12, 6}, std::pair{0, 0}}) {
        std::vector<int> columns(spp, 0), rows(spp, 0);
        for (uint32_t s = 0; s < uint32_t(spp); ++s) {
            const glm::vec2 u = Sampler(3, uint32_t(x), uint32_t(y), s).pixel_2d();
            ++columns[int(u.x * spp)];
            ++rows[int(u.y * spp)];
        }
        EXPECT_EQ(columns, std::vector<int>(spp, 1));
        EXPECT_EQ(rows, std::vector<int>(spp, 1));
    }
}

TEST(FilmRender, FiltersAreDeterministicForAnyThreadCount) {
    for (FilterKind k : {FilterKind::gaussian, FilterKind::mitchell}) {
        RenderOptions o = options(16);
        o.filter = k;
        const Film one = render_synthetic(o);
        o.threads = 3;
        o.tile_size = 5;
        EXPECT_TRUE(same_bits(one, render_synthetic(o)));
        o.filter = FilterKind::box;
        EXPECT_FALSE(same_bits(one, render_synthetic(o)));
        // The filter reaches across the edge: the pixel just right of it sees some hits.
        EXPECT_GT(one.at(4, 1).rgb.r, 0.0f);
    }
}

TEST(FilmRender, AdaptiveSamplingStopsFlatPixelsAndRefinesNoisyOnes) {
    RenderOptions o = options(2048);
    o.noise_threshold = 0.02f;
    RenderStats stats;
    const Film film = render_synthetic(o, &stats);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            SCOPED_TRACE(::testing::Message() << "pixel " << x << ", " << y);
            const FilmPixel& p = film.at(x, y);
            if (!noisy(x, y)) {
                if (y != 1) {
                    EXPECT_EQ(p.samples, uint32_t(adaptive_min_samples));
                }
                continue;
            }
            // Uniform 2u: relative error sqrt(1/3 / n) / 1 < 0.02 needs about 830 samples.
            EXPECT_GT(p.samples, 600u);
            EXPECT_EQ(p.samples % adaptive_batch, 0u);
            const double luminance = 0.2126 * p.rgb.r + 0.7152 * p.rgb.g;
            const double variance = (0.2126 * 2 + 0.7152) * (0.2126 * 2 + 0.7152) / 12.0 /
                                    p.samples;  // Var(Y) of this pixel's samples over n.
            EXPECT_LT(std::sqrt(variance) / luminance, 0.025);
        }
    EXPECT_LT(stats.samples, uint64_t(width * height) * 2048 / 2);

    o.threads = 2;
    o.tile_size = 3;
    EXPECT_TRUE(same_bits(film, render_synthetic(o)));
}

TEST(FilmRender, TimeBudgetEqualsTheRenderOfTheSppItReached) {
    RenderOptions o = options(1 << 20);
    o.time_budget = 1e-9;  // Runs out during the first pass.
    RenderStats stats;
    const Film one_pass = render_synthetic(o, &stats);
    EXPECT_EQ(stats.passes, 1);
    EXPECT_EQ(stats.spp, time_pass_samples);
    EXPECT_TRUE(same_bits(one_pass, render_synthetic(options(time_pass_samples))));

    o.time_budget = 0.05;
    o.threads = 2;
    const Film budget = render_synthetic(o, &stats);
    ASSERT_GE(stats.passes, 1);
    EXPECT_EQ(stats.spp, stats.passes * time_pass_samples);
    EXPECT_TRUE(same_bits(budget, render_synthetic(options(stats.spp))));

    // --spp caps it; with adaptive sampling the same equivalence holds.
    RenderOptions capped = options(10);
    capped.time_budget = 1e6;
    capped.noise_threshold = 0.05f;
    const Film c = render_synthetic(capped, &stats);
    EXPECT_EQ(stats.spp, 10);
    EXPECT_EQ(stats.passes, 3);
    capped.time_budget = 0.0;
    EXPECT_TRUE(same_bits(c, render_synthetic(capped)));
}

}  // namespace
}  // namespace glint
