// Scale invariance: the Cornell box shrunk by 10^4 or grown by 10^4 (positions, camera and
// lights, with point intensities times s^2 so that irradiance is unchanged) renders the same
// image. Ray-origin offsets and the epsilon-free intersector scale with the scene; a fixed
// epsilon would show up here as shadow acne at one end and light leaks at the other.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "accel/bvh.h"
#include "render/direct_integrator.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

/// The scene with every length multiplied by s.
Scene scaled(const Scene& in, float s) {
    Scene out = in;
    for (glm::vec3& p : out.positions) p *= s;
    out.bounds = Aabb{in.bounds.lo * s, in.bounds.hi * s};
    for (CameraSpec& c : out.cameras) {
        c.to_world[3] = glm::vec4(glm::vec3(c.to_world[3]) * s, 1.0f);
        c.xmag *= s;
        c.ymag *= s;
    }
    for (Light& l : out.lights) {
        l.position *= s;
        l.range *= s;
        if (l.type != LightType::directional) l.intensity *= s * s;  // Inverse-square falloff.
    }
    return out;
}

constexpr int size = 64;

Film render_small(const Scene& scene) {
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Environment environment = clay_environment(scene);
    const DirectIntegrator integrator(tracer, environment);
    RenderOptions opt;
    opt.width = opt.height = size;
    opt.spp = 4;
    RenderStats stats;
    Film film = render(Camera(scene.cameras.at(0), size, size), integrator, opt, &stats);
    EXPECT_EQ(stats.dropped_samples, 0u);
    return film;
}

float brightest(const glm::vec3& c) {
    return std::max({c.r, c.g, c.b});
}

/// How far `b` is from the reference `a`: the mean absolute difference relative to the mean
/// value, and the fraction of pixels off by more than 5% (of the pixel, or of 1% of the image's
/// brightest pixel where it is darker than that).
struct Difference {
    double mean_relative = 0.0;
    double fraction_off = 0.0;
};

Difference compare(const Film& a, const Film& b) {
    double abs_sum = 0.0, sum = 0.0, peak = 0.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) peak = std::max(peak, double(brightest(a.at(x, y).rgb)));
    int off = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec3 pa = a.at(x, y).rgb, pb = b.at(x, y).rgb;
            const glm::vec3 d = glm::abs(pa - pb);
            abs_sum += double(d.r) + d.g + d.b;
            sum += double(pa.r) + pa.g + pa.b;
            off += brightest(d) > 0.05 * std::max(double(brightest(pa)), 0.01 * peak);
        }
    return {abs_sum / sum, double(off) / (size * size)};
}

/// A patch of the back wall (z = -1, facing the camera, lit from the point light above): its
/// mean, its coefficient of variation, and its darkest pixel relative to the mean. Shadow acne
/// shows as dark speckles: a larger variation and a near-black minimum.
struct Patch {
    double mean = 0.0, variation = 0.0, darkest = 0.0;
};

Patch back_wall(const Film& f) {
    double sum = 0.0, sum2 = 0.0, lo = 1e30;
    int n = 0;
    for (int y = 15; y < 27; ++y)
        for (int x = 18; x < 46; ++x) {
            const FilmPixel& p = f.at(x, y);
            if (!(p.normal.z > 0.999f)) {
                ADD_FAILURE() << x << ", " << y << " is not on the back wall";
                return {};
            }
            const double v = double(p.rgb.r) + p.rgb.g + p.rgb.b;
            sum += v;
            sum2 += v * v;
            lo = std::min(lo, v);
            ++n;
        }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean, lo / mean};
}

TEST(ScaleInvariance, CornellBoxAtOneTenThousandthAndTenThousandTimesTheSize) {
    const Scene base =
        load_gltf(std::filesystem::path(GLINT_SOURCE_DIR) / "scenes/cornell_box.gltf");
    ASSERT_EQ(base.lights.size(), 1u);
    ASSERT_EQ(base.lights[0].type, LightType::point);
    const Film reference = render_small(base);
    const Patch wall = back_wall(reference);
    std::printf("scale 1: back wall mean %.4f, variation %.4f, darkest %.3f of the mean\n",
                wall.mean, wall.variation, wall.darkest);
    EXPECT_GT(wall.mean, 0.05);  // Lit.

    for (const float s : {1e-4f, 1e4f}) {
        SCOPED_TRACE(s);
        const Film film = render_small(scaled(base, s));
        const Difference d = compare(reference, film);
        const Patch p = back_wall(film);
        std::printf(
            "scale %g: mean |difference| %.5f%%, %.3f%% of pixels off by > 5%%; back wall "
            "mean %.4f, variation %.4f, darkest %.3f of the mean\n",
            s, 100 * d.mean_relative, 100 * d.fraction_off, p.mean, p.variation, p.darkest);
        EXPECT_LT(d.mean_relative, 0.01);
        EXPECT_LT(d.fraction_off, 0.005);
        EXPECT_NEAR(p.mean, wall.mean, 0.01 * wall.mean);
        EXPECT_LT(p.variation, 1.1 * wall.variation + 1e-3);
        EXPECT_GT(p.darkest, 0.9 * wall.darkest);
    }
}

}  // namespace
}  // namespace glint
