#include "bench/alternating_medians.h"
#include "bench/bench_runner.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "accel/bvh.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

Scene cornell() {
    return load_gltf(std::string(GLINT_SOURCE_DIR) + "/scenes/cornell_box.gltf");
}

TEST(RaySets, SameSeedSameRaysAndOneSecondaryPerPrimaryHit) {
    const Scene scene = cornell();
    const Bvh bvh(geometry_triangles(scene));
    const Camera camera(scene.cameras[0], 32, 24);
    const RaySets a = make_ray_sets(scene, bvh, camera, 32, 24, 7);
    const RaySets b = make_ray_sets(scene, bvh, camera, 32, 24, 7);
    ASSERT_EQ(a.primary.size(), 32u * 24u);
    std::size_t hits = 0;
    for (const Ray& r : a.primary) hits += bvh.intersect(r).has_value();
    EXPECT_EQ(a.diffuse.size(), hits);
    EXPECT_EQ(a.shadow.size(), hits);
    EXPECT_GT(hits, a.primary.size() / 2);  // The camera looks into the box.
    for (std::size_t i = 0; i < a.diffuse.size(); ++i) {
        EXPECT_EQ(a.diffuse[i].dir, b.diffuse[i].dir);
        EXPECT_NEAR(glm::length(a.diffuse[i].dir), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(a.shadow[i].dir), 1.0f, 1e-5f);
        // Shadow rays end at the point light, which is inside the box.
        EXPECT_GT(a.shadow[i].t_max, 0.0f);
        EXPECT_LT(a.shadow[i].t_max, 4.0f);
    }
}

/// The bench on the Cornell box at size x size, one timed repeat.
BenchReport bench_cornell(int size, bool embree_robust) {
    const Scene scene = cornell();
    BenchSettings settings;
    settings.width = size;
    settings.height = size;
    settings.repeat = 1;
    settings.threads = 2;
    settings.embree_robust = embree_robust;
    return run_bench(scene, scene.cameras[0], settings);
}

TEST(Bench, ReportsEveryFigureAndKernelsAgreeOnHits) {
    const Scene scene = cornell();
    const BenchReport r = bench_cornell(32, false);
    EXPECT_EQ(r.triangles, scene.triangles.size());
    EXPECT_EQ(r.primary_rays, 1024u);
    EXPECT_GT(r.glint.build_ms, 0.0);
    EXPECT_GT(r.glint.bytes_per_triangle, 0.0);
    EXPECT_GT(r.glint.primary_mrays, 0.0);
    EXPECT_GT(r.glint.diffuse_mrays, 0.0);
    EXPECT_GT(r.glint.shadow_mrays, 0.0);
    EXPECT_GT(r.glint.render_msamples, 0.0);
    EXPECT_GE(r.glint.render_mrays, r.glint.render_msamples);  // At least the camera ray each.
    EXPECT_EQ(r.glint.primary_hits, r.diffuse_rays);  // Every primary hit spawned a bounce.
    EXPECT_EQ(r.embree.has_value(), bench_has_embree());
    if (r.embree) {
        // The same rays give the same hits in both kernels.
        EXPECT_EQ(r.embree->primary_hits, r.glint.primary_hits);
        EXPECT_EQ(r.embree->diffuse_hits, r.glint.diffuse_hits);
        EXPECT_EQ(r.embree->shadow_hits, r.glint.shadow_hits);
        EXPECT_GT(r.embree->primary_mrays, 0.0);
    }
    EXPECT_FALSE(r.embree_robust.has_value());  // Only when asked for.
}

TEST(Bench, RacesEmbreesRobustModeWhenAskedAndItAgreesOnHits) {
    const BenchReport r = bench_cornell(24, true);
    ASSERT_EQ(r.embree_robust.has_value(), bench_has_embree());
    if (!r.embree_robust) return;
    EXPECT_EQ(r.embree_robust->primary_hits, r.glint.primary_hits);
    EXPECT_EQ(r.embree_robust->diffuse_hits, r.glint.diffuse_hits);
    EXPECT_EQ(r.embree_robust->shadow_hits, r.glint.shadow_hits);
    EXPECT_GT(r.embree_robust->primary_mrays, 0.0);
    EXPECT_GT(r.embree_robust->build_ms, 0.0);
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

TEST(AlternatingMedians, WarmsUpEachRunThenTakesTurns) {
    std::string order;
    const std::vector<std::function<void()>> runs = {[&] { order += 'a'; }, [&] { order += 'b'; },
                                                     [&] { order += 'c'; }};
    const std::vector<double> medians = alternating_medians(3, runs);
    EXPECT_EQ(order,
              "abc"
              "abc"
              "abc"
              "abc");  // Warm-up, then three rounds.
    ASSERT_EQ(medians.size(), 3u);
    for (double m : medians) EXPECT_GE(m, 0.0);
}

TEST(AlternatingMedians, TakesTheMedianOfEachRunsOwnTimes) {
    // Run 1 does strictly more work than run 0 on every call, so its median is larger whatever
    // the machine's load (work, not a wall-clock budget, decides).
    volatile unsigned sink = 0;
    auto spin = [&](unsigned n) {
        for (unsigned i = 0; i < n; ++i) sink = sink + i;
    };
    const std::vector<double> medians =
        alternating_medians(5, {[&] { spin(1000); }, [&] { spin(20'000'000); }});
    ASSERT_EQ(medians.size(), 2u);
    EXPECT_LT(medians[0], medians[1]);
}

}  // namespace
}  // namespace glint
