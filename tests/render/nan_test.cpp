// NaN never reaches the framebuffer: an integrator that returns NaN or infinite radiance for
// some samples has exactly those samples dropped, counted in RenderStats::dropped_samples, and
// every pixel comes out finite, averaged over its finite samples only.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "render/renderer.h"

namespace glint {
namespace {

constexpr int width = 16, height = 12, spp = 8;
const glm::vec3 finite_radiance{0.25f, 0.5f, 0.75f};
const glm::vec3 finite_albedo{0.5f, 0.25f, 1.0f};

/// Pixels whose every sample is poisoned.
bool all_poisoned(int x, int y) {
    return x % 4 == 0 && y % 4 == 0;
}

/// Pixels where half the samples are poisoned: those whose stratified u (one per 1/spp of
/// [0, 1)) falls below 1/2.
bool partly_poisoned(int x, int y) {
    return !all_poisoned(x, y) && (x + y) % 2 == 0;
}

/// Returns NaN, +inf or -inf radiance for chosen samples and a constant otherwise, and counts
/// what it poisoned. It finds the pixel from the ray: the test's orthographic camera spans
/// x in [-width/2, width/2] and y in [-height/2, height/2], one unit per pixel.
class PoisonedIntegrator final : public Integrator {
  public:
    SampleResult li(const Ray& ray, Sampler& sampler) const override {
        const float fx = ray.origin.x + 0.5f * width, fy = 0.5f * height - ray.origin.y;
        const int x = int(std::floor(fx)), y = int(std::floor(fy));
        SampleResult r;
        r.hit = true;
        r.depth = 1.0f;
        r.normal = {0, 0, 1};
        r.albedo = finite_albedo;
        r.rays = 1;
        r.radiance = finite_radiance;
        const float u = sampler.get_1d(0);
        if (all_poisoned(x, y) || (partly_poisoned(x, y) && u < 0.5f)) {
            constexpr float inf = std::numeric_limits<float>::infinity();
            const float bad = u < 0.3f   ? std::numeric_limits<float>::quiet_NaN()
                              : u < 0.6f ? inf
                                         : -inf;
            r.radiance[int(u * 10.0f) % 3] = bad;  // One channel is enough to poison a sample.
            r.albedo = glm::vec3(bad);
            ++poisoned_;
        }
        return r;
    }

    /// The AOVs of the centre ray, never poisoned (they are not samples).
    SampleResult first_hit(const Ray&, Sampler&) const override {
        SampleResult r;
        r.hit = true;
        r.depth = 1.0f;
        return r;
    }

    uint64_t poisoned() const { return poisoned_; }

  private:
    mutable std::atomic<uint64_t> poisoned_{0};
};

TEST(Renderer, NanAndInfiniteSamplesAreDroppedAndCounted) {
    // The pixel lookup above needs every sample strictly inside its pixel.
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (uint32_t s = 0; s < spp; ++s) {
                const glm::vec2 o = Sampler(0, uint32_t(x), uint32_t(y), s).pixel_2d();
                ASSERT_TRUE(o.x > 1e-4f && o.x < 0.9999f && o.y > 1e-4f && o.y < 0.9999f) << s;
            }
    CameraSpec spec;
    spec.projection = Projection::orthographic;
    spec.xmag = 0.5f * width;
    spec.ymag = 0.5f * height;
    RenderOptions opt;
    opt.width = width;
    opt.height = height;
    opt.spp = spp;
    opt.threads = 2;
    opt.tile_size = 5;  // Several tiles, summed from both threads.
    const PoisonedIntegrator integrator;
    RenderStats stats;
    const Film film = render(Camera(spec, width, height), integrator, opt, &stats);

    EXPECT_EQ(stats.samples, uint64_t(width * height * spp));
    EXPECT_GT(integrator.poisoned(), uint64_t((width / 4) * (height / 4) * spp));
    EXPECT_EQ(stats.dropped_samples, integrator.poisoned());
    int partly = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            SCOPED_TRACE(::testing::Message() << "pixel " << x << ", " << y);
            const FilmPixel& p = film.at(x, y);
            for (float c : {p.rgb.r, p.rgb.g, p.rgb.b, p.alpha, p.albedo.r, p.albedo.g, p.albedo.b})
                ASSERT_TRUE(std::isfinite(c));
            if (all_poisoned(x, y)) {
                // Nothing to average: the pixel stays at the film's cleared value.
                EXPECT_EQ(p.rgb, glm::vec3(0.0f));
                EXPECT_EQ(p.alpha, 0.0f);
            } else {
                // The mean of the finite samples alone, exactly (they are all equal).
                EXPECT_EQ(p.rgb, finite_radiance);
                EXPECT_EQ(p.albedo, finite_albedo);
                EXPECT_EQ(p.alpha, 1.0f);
                partly += partly_poisoned(x, y);
            }
        }
    EXPECT_GT(partly, 0);
}

}  // namespace
}  // namespace glint
