#include "render/debug_integrator.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "accel/bvh.h"
#include "render/path_integrator.h"

namespace glint {
namespace {

/// A 4 x 4 floor at y = 0 facing +Y, and a wall at x = 1.5 facing -X, one material each.
Scene floor_and_wall() {
    Scene s;
    s.source = "test";
    s.positions = {{-2, 0, -2},   {2, 0, -2},   {2, 0, 2},    {-2, 0, 2},
                   {1.5f, 0, -2}, {1.5f, 0, 2}, {1.5f, 3, 2}, {1.5f, 3, -2}};
    s.normals = {{0, 1, 0},  {0, 1, 0},  {0, 1, 0},  {0, 1, 0},
                 {-1, 0, 0}, {-1, 0, 0}, {-1, 0, 0}, {-1, 0, 0}};
    s.texcoords0.assign(s.positions.size(), glm::vec2(0));
    s.texcoords1 = s.texcoords0;
    s.colors.assign(s.positions.size(), glm::vec4(1));
    s.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}};
    s.triangle_materials = {0, 0, 1, 1};
    s.materials.resize(2);
    s.materials[0].base_color_factor = {0.2f, 0.4f, 0.6f, 1.0f};
    s.materials[1].double_sided = true;
    for (const glm::vec3& p : s.positions) s.bounds.extend(p);
    return s;
}

SampleResult trace(const Integrator& integrator, const Ray& ray, uint32_t sample = 0) {
    Sampler sampler(0, 1, 2, sample);
    return integrator.li(ray, sampler);
}

TEST(DebugIntegrator, ViewsShowTheFirstHit) {
    const Scene scene = floor_and_wall();
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Ray down{{-1, 2, 0}, {0, -1, 0}};
    const float diagonal = glm::length(scene.bounds.hi - scene.bounds.lo);

    const SampleResult n = trace(DebugIntegrator(tracer, DebugView::normals), down);
    EXPECT_EQ(n.radiance, glm::vec3(0.5f, 1.0f, 0.5f));
    const SampleResult a = trace(DebugIntegrator(tracer, DebugView::albedo), down);
    EXPECT_EQ(a.radiance, glm::vec3(0.2f, 0.4f, 0.6f));
    const SampleResult d = trace(DebugIntegrator(tracer, DebugView::depth), down);
    EXPECT_NEAR(d.radiance.x, 2.0f / diagonal, 1e-6f);
    EXPECT_EQ(d.position, glm::vec3(-1, 0, 0));

    const SampleResult miss =
        trace(DebugIntegrator(tracer, DebugView::albedo), Ray{{0, 2, 0}, {0, 1, 0}});
    EXPECT_FALSE(miss.hit);
    EXPECT_EQ(miss.radiance, glm::vec3(0.0f));
}

TEST(DebugIntegrator, AmbientOcclusionDarkensTheCornerOnly) {
    const Scene scene = floor_and_wall();
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const DebugIntegrator ao(tracer, DebugView::ao);
    auto mean_ao = [&](glm::vec3 p) {
        double sum = 0;
        for (uint32_t i = 0; i < 2000; ++i)
            sum += trace(ao, Ray{p + glm::vec3(0, 1, 0), {0, -1, 0}}, i).radiance.x;
        return sum / 2000;
    };
    // Open floor, farther from the wall than the AO radius (a tenth of the scene): unoccluded.
    EXPECT_EQ(mean_ao({-1.5f, 0, 0}), 1.0);
    // At the foot of the wall it hides the half of the cosine-weighted hemisphere that leans
    // towards it, less the few directions so flat that they meet it beyond the AO radius.
    const double corner = mean_ao({1.45f, 0, 0});
    EXPECT_GT(corner, 0.5);
    EXPECT_LT(corner, 0.56);
}

TEST(Tracer, BlendedSurfacesLetThroughOneMinusAlphaOfTheRays) {
    Scene scene = floor_and_wall();
    scene.materials[0].alpha_mode = AlphaMode::blend;
    scene.materials[0].base_color_factor.a = 0.3f;
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Ray down{{-1, 2, 0}, {0, -1, 0}};
    EXPECT_TRUE(tracer.closest(down));  // Without a random stream blending is opaque.
    int passed = 0;
    constexpr int n = 20000;
    for (int i = 0; i < n; ++i) {
        Rng rng(1, 2, 3, uint32_t(i));
        passed += !tracer.occluded(Ray{down.origin, down.dir, 0.0f, 10.0f}, &rng);
    }
    EXPECT_NEAR(double(passed) / n, 0.7, 0.01);

    // Through the path tracer, the floor at alpha 0.3 shows 30% of its own colour over the
    // black below it, under a white sky.
    const PathIntegrator path(tracer, Environment(glm::vec3(1.0f)), PathOptions{0, false, {}});
    double coverage = 0;
    for (int i = 0; i < n; ++i) coverage += trace(path, down, uint32_t(i)).hit ? 1.0 : 0.0;
    EXPECT_NEAR(coverage / n, 0.3, 0.01);
}

}  // namespace
}  // namespace glint
