#include "accel/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>
#include <limits>
#include <random>
#include <utility>

#include "random_soup.h"

namespace glint {
namespace {

std::optional<Hit> brute_force(const std::vector<Triangle>& tris, Ray ray) {
    std::optional<Hit> best;
    for (uint32_t i = 0; i < tris.size(); ++i)
        if (auto h = intersect(tris[i], ray)) {
            best = Hit{h->t, h->u, h->v, i};
            ray.t_max = h->t;
        }
    return best;
}

Ray random_ray(std::mt19937& gen) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Ray r{{2 * u(gen), 2 * u(gen), 2 * u(gen)}, glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})};
    return r;
}

TEST(Bvh, MatchesBruteForceOnRandomRays) {
    const auto tris = random_soup(3000, 1);
    const Bvh bvh(tris);
    std::mt19937 gen(2);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        Ray ray = random_ray(gen);
        if (i % 3 == 0) ray.t_max = 1.0f;
        if (i % 5 == 0) ray.t_min = 0.5f;
        const auto expected = brute_force(tris, ray);
        const auto got = bvh.intersect(ray);
        ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << i;
        EXPECT_EQ(bvh.occluded(ray), expected.has_value()) << "ray " << i;
        if (expected) {
            ++hits;
            EXPECT_EQ(got->t, expected->t) << "ray " << i;
            // Equal t on two triangles is possible only where they touch; prims match otherwise.
            if (got->prim != expected->prim) {
                EXPECT_EQ(got->t, expected->t);
            } else {
                EXPECT_EQ(got->u, expected->u);
                EXPECT_EQ(got->v, expected->v);
            }
        }
    }
    EXPECT_GT(hits, 2000);
}

TEST(Bvh, HandlesDegenerateInput) {
    // Empty scene.
    const Bvh empty(std::vector<Triangle>{});
    EXPECT_FALSE(empty.intersect(Ray{{0, 0, 5}, {0, 0, -1}}));
    EXPECT_FALSE(empty.occluded(Ray{{0, 0, 5}, {0, 0, -1}}));

    // Many triangles with one and the same centroid, and NaN triangles mixed in.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<Triangle> tris;
    for (int i = 0; i < 100; ++i) {
        const float s = 1.0f + float(i);
        tris.push_back({{-s, -s, float(i)}, {s, -s, float(i)}, {0, 2 * s, float(i)}});
        tris.push_back({{nan, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    }
    const Bvh bvh(tris);
    const auto hit = bvh.intersect(Ray{{0, 0, 1000}, {0, 0, -1}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->prim, 198u);  // The triangle at z = 99 is the nearest.
    EXPECT_FLOAT_EQ(hit->t, 901.0f);
    EXPECT_GE(bvh.node_count(), 3u);  // Coincident centroids were still split.
}

TEST(Bvh, BinsCentroidsAtTheLimitsOfFloat) {
    // Centroid extents near FLT_MIN make bins / extent infinite, and extents near FLT_MAX
    // overflow c - lo; either used to turn a bin index into NaN (found by fuzzing; the
    // sanitizer build catches the undefined cast). The tree must still agree with brute force.
    for (const auto& [step, size] : {std::pair(3e-38f, 3e-38f), std::pair(1e38f, 1e37f)}) {
        SCOPED_TRACE(step);
        std::vector<Triangle> tris;
        for (int i = -3; i <= 3; ++i) {
            const float x = float(i) * step;
            tris.push_back({{x, 0, 0}, {x + size, 0, 0}, {x, size, 0}});
        }
        const Bvh bvh(tris);
        for (int i = -3; i <= 3; ++i) {
            const Ray ray{{float(i) * step + 0.25f * size, 0.25f * size, 1}, {0, 0, -1}};
            const auto expected = brute_force(tris, ray);
            const auto got = bvh.intersect(ray);
            ASSERT_EQ(got.has_value(), expected.has_value()) << i;
            if (got) {
                EXPECT_EQ(got->prim, expected->prim) << i;
            }
        }
    }
}

TEST(Bvh, AnyHitRespectsTheSegment) {
    const std::vector<Triangle> tris{{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}};
    const Bvh bvh(tris);
    Ray ray{{0, 0, 2}, {0, 0, -1}};
    ray.t_max = 1.5f;
    EXPECT_FALSE(bvh.occluded(ray));
    ray.t_max = 2.5f;
    EXPECT_TRUE(bvh.occluded(ray));
    ray.t_min = 2.1f;
    EXPECT_FALSE(bvh.occluded(ray));
}

TEST(Bvh, SahTreeIsShallowAndCompact) {
    const auto tris = random_soup(100000, 3, 0.01f);
    const Bvh bvh(tris);
    EXPECT_LT(bvh.depth(), 40);
    EXPECT_LT(bvh.memory_bytes(), tris.size() * 120);
}

TEST(Bvh, ParallelBuildGivesTheSameTreeForAnyThreadCount) {
    // Large enough for dozens of subtrees to be built as separate tasks.
    const auto tris = random_soup(150000, 8, 0.02f);
    const BvhTree one = build_bvh_tree(tris, BvhOptions{.threads = 1});
    ASSERT_GT(one.nodes.size(), 10000u);
    for (int threads : {2, 3, 8}) {
        const BvhTree many = build_bvh_tree(tris, BvhOptions{.threads = threads});
        ASSERT_EQ(many.nodes.size(), one.nodes.size()) << threads;
        EXPECT_EQ(many.prim_ids, one.prim_ids) << threads;
        EXPECT_EQ(many.depth, one.depth) << threads;
        for (std::size_t i = 0; i < one.nodes.size(); ++i) {
            const BvhNode &a = one.nodes[i], &b = many.nodes[i];
            ASSERT_TRUE(a.first == b.first && a.count == b.count && a.bounds.lo == b.bounds.lo &&
                        a.bounds.hi == b.bounds.hi)
                << "node " << i << ", " << threads << " threads";
        }
    }
    // Every triangle is in exactly one leaf, and each inner node's box holds its children's.
    std::vector<int> seen(tris.size(), 0);
    for (const BvhNode& n : one.nodes) {
        if (n.is_leaf()) {
            for (uint32_t i = n.first; i < n.first + n.count; ++i) ++seen[one.prim_ids[i]];
            continue;
        }
        for (const BvhNode& c : {one.nodes[n.first], one.nodes[n.first + 1]}) {
            EXPECT_EQ(glm::min(n.bounds.lo, c.bounds.lo), n.bounds.lo);
            EXPECT_EQ(glm::max(n.bounds.hi, c.bounds.hi), n.bounds.hi);
        }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), std::ptrdiff_t(tris.size()));
}

}  // namespace
}  // namespace glint
