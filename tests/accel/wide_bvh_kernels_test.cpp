#include "accel/wide_bvh_kernels.h"

#include <gtest/gtest.h>

#include <cstring>
#include <glm/geometric.hpp>
#include <limits>
#include <random>

namespace glint {
namespace {

constexpr float inf = std::numeric_limits<float>::infinity();

wide::SimdRay simd_ray(const Ray& ray) {
    return wide::make_simd_ray(ray);
}

// make_simd_ray computes in SSE lanes what the scalar code computes per component: the frame,
// 1/d and the fused offsets, bit for bit, for directions with zeros of either sign, subnormal
// and huge components too.
TEST(WideKernels, TheSimdRayIsTheScalarSetUpBitForBit) {
    std::mt19937 gen(24);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const float specials[] = {0.0f, -0.0f, 1e-40f, -3e-39f, 1e30f};
    for (int i = 0; i < 20000; ++i) {
        Ray ray{{4 * u(gen), 4 * u(gen), 4 * u(gen)}, {u(gen), u(gen), u(gen)}};
        if (i % 4 == 1) ray.dir[i % 3] = specials[i % 5];
        if (i % 6 == 2) ray.origin[(i + 1) % 3] = i % 12 == 2 ? 0.0f : 3e38f;
        const RayFrame f = make_ray_frame(ray);
        const glm::vec3 inv = inverse_direction(ray.dir);
        const auto fused = fused_slab_tests ? fused_slab_ray(ray.origin, inv) : std::nullopt;
        const wide::SimdRay r = wide::make_simd_ray(ray);
        auto same = [](float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; };
        ASSERT_EQ(r.tri.kx, f.kx) << i;
        ASSERT_EQ(r.tri.ky, f.ky) << i;
        ASSERT_EQ(r.tri.kz, f.kz) << i;
        ASSERT_TRUE(same(r.tri.shear_x, f.shear_x) && same(r.tri.shear_y, f.shear_y) &&
                    same(r.tri.shear_z, f.shear_z))
            << i;
        ASSERT_EQ(r.fused, fused.has_value()) << i;
        for (int a = 0; a < 3; ++a) {
            ASSERT_TRUE(same(r.inv_dir[a], inv[a])) << i << " axis " << a;
            if (!fused) continue;
            ASSERT_TRUE(same(r.entry_offset[a], fused->entry_offset[a])) << i << " axis " << a;
            ASSERT_TRUE(same(r.exit_offset[a], fused->exit_offset[a])) << i << " axis " << a;
        }
    }
}

// The SIMD node tests must be geometry/aabb.h's slab tests lane for lane: the fused form where
// the build has FMA and the ray allows it, pbrt's form otherwise (rays with zero direction
// components here), so that the wide BVH visits exactly the leaves the binary one does.
TEST(WideKernels, NodeTestsAreTheScalarSlabTestsLaneForLane) {
    std::mt19937 gen(23);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int entered = 0, fused_rays = 0;
    for (int i = 0; i < 20000; ++i) {
        Ray ray{{2 * u(gen), 2 * u(gen), 2 * u(gen)},
                glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})};
        if (i % 5 == 0) ray.dir = glm::normalize(glm::vec3{0, u(gen), u(gen)});
        if (i % 3 == 0) ray.t_max = 1.0f + u(gen);
        const glm::vec3 inv = inverse_direction(ray.dir);
        const auto fused = fused_slab_tests ? fused_slab_ray(ray.origin, inv) : std::nullopt;
        const wide::SimdRay r = simd_ray(ray);
        ASSERT_EQ(r.fused, fused.has_value());
        fused_rays += r.fused;
        WideBvh::Node node{};
        Aabb boxes[WideBvh::width];
        for (int k = 0; k < WideBvh::width; ++k) {
            // Boxes about the ray, which it enters, grazes or misses.
            const glm::vec3 c =
                ray.origin + (1.5f + u(gen)) * ray.dir + 0.4f * glm::vec3{u(gen), u(gen), u(gen)};
            const glm::vec3 h{u(gen), u(gen), u(gen)};
            boxes[k] = {c - 0.3f * glm::abs(h), c + 0.3f * glm::abs(h)};
            for (int a = 0; a < 3; ++a) {
                node.lo[a][k] = boxes[k].lo[a];
                node.hi[a][k] = boxes[k].hi[a];
            }
        }
        const float t_cull = slab_cull_distance(ray.t_max);
        alignas(32) float sse_enter[WideBvh::width];
        const int sse = wide::slab8_sse(node, r, ray.t_min, t_cull, sse_enter);
#ifdef __AVX2__
        alignas(32) float avx_enter[WideBvh::width];
        const int avx = wide::slab8_avx2(node, r, ray.t_min, t_cull, avx_enter);
        ASSERT_EQ(avx, sse) << "ray " << i;
#endif
        for (int k = 0; k < WideBvh::width; ++k) {
            const float enter = fused ? fused_slab_entry(boxes[k], *fused, ray.t_min, ray.t_max)
                                      : slab_entry(boxes[k], ray.origin, inv, ray.t_min, ray.t_max);
            ASSERT_EQ(sse >> k & 1, enter != inf) << "ray " << i << " box " << k;
            if (enter == inf) continue;
            ++entered;
            ASSERT_EQ(sse_enter[k], enter) << "ray " << i << " box " << k;
#ifdef __AVX2__
            ASSERT_EQ(avx_enter[k], enter) << "ray " << i << " box " << k;
#endif
        }
    }
    EXPECT_GT(entered, 20000);
    if (fused_slab_tests) {
        EXPECT_GT(fused_rays, 15000);
    }
}

// The segment's start, lane by lane as in the scalar past_start: inclusive, except at 0.
TEST(WideKernels, PastStartIsTheScalarOneLaneForLane) {
    const float values[] = {-1.0f, -0.0f, 0.0f, 1e-45f, 0.5f, inf};
    for (float t_min : values)
        for (float t : values) {
            const int lanes = wide::bits(wide::past_start(wide::F4::all(t), wide::F4::all(t_min)));
            EXPECT_EQ(lanes, past_start(t, t_min) ? 15 : 0) << t << " from " << t_min;
        }
    EXPECT_FALSE(past_start(-0.0f, 0.0f));
    EXPECT_FALSE(past_start(0.0f, 0.0f));
    EXPECT_FALSE(past_start(0.0f, -0.0f));
    EXPECT_TRUE(past_start(1e-45f, 0.0f));
    EXPECT_TRUE(past_start(0.5f, 0.5f));
    EXPECT_FALSE(past_start(0.4f, 0.5f));
}

}  // namespace
}  // namespace glint
