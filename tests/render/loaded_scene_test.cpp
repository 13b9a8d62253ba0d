// Bad glTF input carried on past the loader: what the loader lets through must frame, build and
// render cleanly (no NaN sample, a BVH that agrees with itself, the camera's output size).
// Fixtures in tests/data/gltf/bad/ (regenerate them with tests/data/make_fixtures.py).

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <string>

#include "accel/bvh.h"
#include "render/camera.h"
#include "render/direct_integrator.h"
#include "render/framing.h"
#include "render/renderer.h"
#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

/// Renders the scene small through its framing camera: no sample may be NaN or infinite.
void expect_clean_render(const Scene& s) {
    const Bvh bvh(geometry_triangles(s));
    const Tracer tracer(s, bvh);
    const DirectIntegrator integrator(tracer, clay_environment(s));
    RenderOptions opt;
    opt.width = opt.height = 24;
    opt.spp = 2;
    RenderStats stats;
    const Film film = render(Camera(framing_camera(s, {1.0f}), 24, 24), integrator, opt, &stats);
    EXPECT_EQ(stats.dropped_samples, 0u);
    float coverage = 0.0f;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const FilmPixel& p = film.at(x, y);
            ASSERT_TRUE(std::isfinite(p.rgb.r + p.rgb.g + p.rgb.b)) << x << ", " << y;
            coverage += p.alpha;
        }
    EXPECT_GT(coverage, 0.0f);  // The good geometry is in view.
}

TEST(GltfBadInput, NonFinitePositionsSkipThoseTrianglesOnce) {
    const Scene s = load("bad/warn_nan_positions.gltf");
    expect_consistent(s);
    expect_one_warning(s, "warn_nan_positions.gltf",
                       "mesh 0 primitive 1: 3 triangles with NaN or infinite positions skipped");
    // The quad plus the one finite triangle of primitive 1, (2,0,0) (3,0,0) (3,1,0).
    ASSERT_EQ(s.triangles.size(), 3u);
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
        const Triangle t = s.triangle(i);
        for (const glm::vec3& p : {t.p0, t.p1, t.p2})
            EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << i;
    }
    // The unused NaN and infinite vertices do not reach the bounds (which frame the camera).
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(3, 1, 0)));
    expect_clean_render(s);
}

TEST(GltfBadInput, DegenerateTrianglesLoadAndRender) {
    const Scene s = load("bad/degenerate_triangles.gltf");
    expect_consistent(s);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.triangles.size(), 6u);  // Kept: the intersector rejects what cannot be hit.
    for (const glm::vec3& n : s.normals) {
        const float len = glm::length(n);
        EXPECT_TRUE(len == 0.0f || std::abs(len - 1.0f) < eps) << len;  // Zero when undefined.
    }
    expect_clean_render(s);
}

TEST(GltfBadInput, CameraWithZeroAspectRatioUsesTheOutputRatio) {
    // tinygltf cannot tell "aspectRatio": 0 from a missing one; both mean "the output's".
    const Scene s = load("bad/camera_aspect_zero.gltf");
    expect_quad(s);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.cameras[0].aspect_ratio, 0.0f);
    EXPECT_EQ(default_resolution(&s.cameras[0]), glm::ivec2(1280, 720));
}

TEST(GltfBadInput, OrthographicCameraWithNegativeMagnificationWarns) {
    for (const char* axis : {"xmag", "ymag"}) {
        const std::string name = std::string("warn_camera_") + axis + "_negative.gltf";
        SCOPED_TRACE(name);
        const Scene s = load("bad/" + name);
        expect_quad(s);
        expect_one_warning(s, name,
                           std::string("camera 0: orthographic ") + axis + " " +
                               (axis[0] == 'x' ? "-2" : "-1") + " is negative, which mirrors");
        ASSERT_EQ(s.cameras.size(), 1u);
        EXPECT_EQ(default_resolution(&s.cameras[0]), glm::ivec2(1440, 720));  // |xmag / ymag|.
    }
}

// --- Fuzzing regressions (tests/fuzz; run the sanitizer build to see the original failures) ---

TEST(GltfFuzzRegression, BvhOverCentroidsCloserThanBinResolution) {
    // A fan of five vertices around 3e-38: the BVH's bin scale 16 / extent overflowed to +inf
    // and the lowest centroid's bin became int(NaN), undefined behaviour.
    const Scene s = load("bad/fuzz_bvh_tiny_centroids.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.triangles.size(), 3u);
    const Bvh bvh(geometry_triangles(s));
    const Ray ray{{2e-38f, 1e-38f, 1}, {0, 0, -1}};
    EXPECT_EQ(bvh.occluded(ray), bvh.intersect(ray).has_value());
}

}  // namespace
}  // namespace glint
