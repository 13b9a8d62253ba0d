#include "accel/wide_bvh.h"

#include <gtest/gtest.h>

#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <random>

#include "random_soup.h"

namespace glint {
namespace {

/// The wide BVH must return exactly what the scalar BVH returns: same t, same barycentrics and
/// the same triangle, even where two triangles are hit at exactly the same t.
void expect_same_hits_as_scalar(const std::vector<Triangle>& tris, const WideBvh& wide,
                                unsigned seed, int rays, int min_hits) {
    const Bvh scalar(tris);
    std::mt19937 gen(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits = 0, next_hits = 0;
    for (int i = 0; i < rays; ++i) {
        Ray ray{{2 * u(gen), 2 * u(gen), 2 * u(gen)},
                glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})};
        if (i % 4 == 1) ray.dir = glm::normalize(glm::vec3{0, u(gen), u(gen)});  // Zero components.
        if (i % 4 == 2) ray.dir = {0, 0, u(gen) < 0 ? -1.0f : 1.0f};
        if (i % 3 == 0) ray.t_max = 1.5f;
        if (i % 5 == 0) ray.t_min = 0.3f;
        const auto a = scalar.intersect(ray);
        const auto b = wide.intersect(ray);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << i;
        ASSERT_EQ(scalar.occluded(ray), wide.occluded(ray)) << "ray " << i;
        if (!a) continue;
        ++hits;
        ASSERT_EQ(a->t, b->t) << "ray " << i;
        ASSERT_EQ(a->prim, b->prim) << "ray " << i;  // Ties go to the lower index in both.
        ASSERT_EQ(a->u, b->u) << "ray " << i;
        ASSERT_EQ(a->v, b->v) << "ray " << i;
        // Skipping the triangle hit: both find the same next one, or both none.
        const Ray skipping = leaving(ray, *a);
        const auto next_a = scalar.intersect(skipping), next_b = wide.intersect(skipping);
        ASSERT_EQ(next_a.has_value(), next_b.has_value()) << "ray " << i;
        ASSERT_EQ(scalar.occluded(skipping), wide.occluded(skipping)) << "ray " << i;
        if (!next_a) continue;
        ++next_hits;
        ASSERT_NE(next_b->prim, a->prim) << "ray " << i;
        ASSERT_EQ(next_a->prim, next_b->prim) << "ray " << i;
        ASSERT_EQ(next_a->t, next_b->t) << "ray " << i;
    }
    EXPECT_GT(hits, min_hits);  // The rays really exercise hits.
    if (tris.size() > 1000) {
        EXPECT_GT(next_hits, min_hits / 4);  // Skips exercised too.
    }
}

void expect_same_as_scalar(const std::vector<Triangle>& tris, unsigned seed, int rays, int min_hits,
                           const BvhOptions& wide_options = {}) {
    expect_same_hits_as_scalar(tris, WideBvh(tris, wide_options), seed, rays, min_hits);
}

TEST(WideBvh, MatchesTheScalarBvhExactly) {
    expect_same_as_scalar(random_soup(20000, 1, 0.05f), 2, 50000, 5000);
    expect_same_as_scalar(random_soup(7, 3, 0.8f), 4, 20000,
                          500);  // Fewer triangles than one leaf.
    expect_same_as_scalar(random_soup(1, 5, 1.5f), 6, 5000, 100);
}

// Pre-splitting changes only which boxes hold a triangle, never the triangle tested, so the
// hits are still exactly the scalar BVH's; a piece's box that missed part of its triangle would
// lose hits there.
// A ray leaving a triangle skips it, in the wide and the scalar BVH, for nearest hits and for
// shadow queries, and only it: the next triangle is still found.
TEST(WideBvh, ARaySkipsTheTriangleItLeaves) {
    for (const int n : {3, 8}) {
        // n parallel triangles stacked along z, 0.1 apart, the lowest first.
        std::vector<Triangle> stack;
        for (int k = 0; k < n; ++k) {
            const float z = 0.1f * float(k);
            stack.push_back({{-1, -1, z}, {1, -1, z}, {0, 1, z}});
        }
        const WideBvh wide(stack);
        const Bvh scalar(stack);
        for (const Accelerator* accel :
             {static_cast<const Accelerator*>(&wide), static_cast<const Accelerator*>(&scalar)}) {
            // From just below triangle k (an origin that rounding left on the wrong side of the
            // triangle it leaves): without the skip it is met at once.
            for (int k = 0; k < n; ++k) {
                Ray up{{0.0f, 0.0f, 0.1f * float(k) - 1e-3f}, {0, 0, 1}};
                const std::optional<Hit> on = accel->intersect(up);
                ASSERT_TRUE(on);
                EXPECT_EQ(on->prim, uint32_t(k));
                up.skip_prim = uint32_t(k);
                const std::optional<Hit> next = accel->intersect(up);
                ASSERT_EQ(next.has_value(), k + 1 < n) << "n " << n << ", k " << k;
                if (next) {
                    EXPECT_EQ(next->prim, uint32_t(k + 1));
                }
                // A shadow ray that ends before the next triangle is not blocked by its own.
                up.t_max = 0.05f;
                EXPECT_FALSE(accel->occluded(up)) << "n " << n << ", k " << k;
                up.skip_prim = no_prim;
                EXPECT_TRUE(accel->occluded(up)) << "n " << n << ", k " << k;
            }
        }
    }
}

TEST(WideBvh, PreSplitTreesReturnTheSameHits) {
    const BvhOptions split{.split_budget = 3.0f};
    EXPECT_GT(WideBvh(sliver_soup(3000, 11), split).packet_count(),
              WideBvh(sliver_soup(3000, 11)).packet_count() * 3 / 2);  // Really split.
    expect_same_as_scalar(sliver_soup(3000, 11), 12, 40000, 2500, split);
    expect_same_as_scalar(random_soup(5000, 13, 0.2f), 14, 20000, 2000, split);
}

/// `tris` moved the way an animation moves a mesh: each triangle by an offset that varies
/// smoothly over space (a twist about y and a wave), so neighbours stay neighbours.
std::vector<Triangle> moved(std::vector<Triangle> tris, float amount) {
    auto move = [amount](glm::vec3 p) {
        const float a = amount * p.y, c = std::cos(a), s = std::sin(a);
        return glm::vec3(c * p.x - s * p.z, p.y + 0.3f * amount * std::sin(3.0f * p.x),
                         s * p.x + c * p.z);
    };
    for (Triangle& t : tris) t = {move(t.p0), move(t.p1), move(t.p2)};
    return tris;
}

// A refitted tree keeps its shape but must return exactly a new build's hits (and the scalar
// BVH's), for small and large motions, from plain and from pre-split trees. Its cost against a
// new build's grows with the motion, and a plain tree's returns to the build's exactly when the
// triangles come back (a pre-split one's does not: refit boxes hold whole triangles).
TEST(WideBvh, RefitGivesExactlyTheHitsOfANewBuild) {
    for (const float split : {0.0f, 3.0f}) {
        SCOPED_TRACE(split);
        const BvhOptions options{.split_budget = split};
        const std::vector<Triangle> rest = random_soup(8000, 21, 0.06f);
        WideBvh wide(rest, options);
        const double built_cost = wide.surface_cost();
        double last_ratio = 0.0;
        for (const float amount : {0.05f, 0.5f, 2.0f}) {
            SCOPED_TRACE(amount);
            const std::vector<Triangle> posed = moved(rest, amount);
            wide.refit(posed);
            expect_same_hits_as_scalar(posed, wide, 22, 20000, 2000);
            const double ratio = wide.surface_cost() / WideBvh(posed, options).surface_cost();
            EXPECT_GT(ratio, last_ratio);
            last_ratio = ratio;
        }
        EXPECT_GT(last_ratio, 1.5);  // Far from the build it started from, a refit is poor.
        // The subtrees refitted on one thread or several: the same tree.
        WideBvh one(rest, options), two(rest, options);
        one.refit(moved(rest, 0.5f), 1);
        two.refit(moved(rest, 0.5f), 2);
        EXPECT_EQ(one.surface_cost(), two.surface_cost());
        expect_same_hits_as_scalar(moved(rest, 0.5f), two, 24, 5000, 500);
        wide.refit(rest);
        if (split == 0.0f) {
            EXPECT_EQ(wide.surface_cost(), built_cost);
        }
        expect_same_hits_as_scalar(rest, wide, 23, 20000, 2000);
    }
}

TEST(WideBvh, AxisAlignedQuadsAndRaysInTheirPlanes) {
    // A unit cube of 12 triangles: rays along its faces must behave as in the scalar BVH.
    const glm::vec3 v[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                          {3, 6, 2}, {3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
    std::vector<Triangle> cube;
    for (auto& t : f) cube.push_back({v[t[0]], v[t[1]], v[t[2]]});
    const Bvh scalar(cube);
    const WideBvh wide(cube);
    for (float y : {0.0f, 0.5f, 1.0f})
        for (float z : {0.0f, 0.25f, 1.0f}) {
            const Ray ray{{-1, y, z}, {1, 0, 0}};
            const auto a = scalar.intersect(ray), b = wide.intersect(ray);
            ASSERT_EQ(a.has_value(), b.has_value()) << y << " " << z;
            if (a) {
                EXPECT_EQ(a->t, b->t);
            }
        }
    // From inside, every direction hits the cube.
    std::mt19937 gen(9);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 10000; ++i) {
        const Ray ray{{0.5f, 0.5f, 0.5f}, glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})};
        ASSERT_TRUE(wide.intersect(ray)) << i;
    }
}

TEST(WideBvh, EmptyAndNonFiniteInput) {
    const WideBvh empty(std::vector<Triangle>{});
    EXPECT_FALSE(empty.intersect(Ray{{0, 0, 5}, {0, 0, -1}}));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<Triangle> tris{{{nan, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                                     {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}}};
    const WideBvh wide(tris);
    const auto hit = wide.intersect(Ray{{0, 0, 5}, {0, 0, -1}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->prim, 1u);
    EXPECT_FALSE(wide.intersect(Ray{{0, 0, 5}, {nan, 0, -1}}));
}

TEST(WideBvh, SseAndAvx2NodeTestsGiveTheSameHits) {
    if (best_node_isa() != NodeIsa::avx2) GTEST_SKIP() << "built without AVX2 (GLINT_AVX2=OFF)";
    const auto tris = random_soup(20000, 11, 0.05f);
    const WideBvh sse(tris, {}, NodeIsa::sse), avx2(tris, {}, NodeIsa::avx2);
    std::mt19937 gen(12);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits = 0;
    for (int i = 0; i < 50000; ++i) {
        Ray ray{{2 * u(gen), 2 * u(gen), 2 * u(gen)},
                glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})};
        if (i % 4 == 1) ray.dir = glm::normalize(glm::vec3{0, u(gen), u(gen)});
        if (i % 3 == 0) ray.t_max = 1.5f;
        const auto a = sse.intersect(ray), b = avx2.intersect(ray);
        ASSERT_EQ(a.has_value(), b.has_value()) << i;
        ASSERT_EQ(sse.occluded(ray), avx2.occluded(ray)) << i;
        if (!a) continue;
        ++hits;
        ASSERT_TRUE(a->t == b->t && a->u == b->u && a->v == b->v && a->prim == b->prim) << i;
    }
    EXPECT_GT(hits, 5000);
}

/// The least summed surface area of the wide nodes below the root that any collapse of `tree`
/// into nodes of eight children can have, by trying every one: a wide node's children are a cut
/// of its binary subtree (nodes whose subtrees hold each of its leaves once) of at most eight
/// nodes, each a leaf or a wide node of its own. Exhaustive, for trees of a few dozen leaves.
double least_wide_node_area(const BvhTree& tree) {
    using Cut = std::vector<uint32_t>;
    const auto& nodes = tree.nodes;
    std::map<uint32_t, std::vector<Cut>> cuts_of;
    std::function<const std::vector<Cut>&(uint32_t)> cuts = [&](uint32_t n) -> const auto& {
        if (auto it = cuts_of.find(n); it != cuts_of.end()) return it->second;
        std::vector<Cut> all = {{n}};
        if (!nodes[n].is_leaf())
            for (const Cut& a : cuts(nodes[n].first))
                for (const Cut& b : cuts(nodes[n].first + 1))
                    if (a.size() + b.size() <= 8) {
                        Cut both = a;
                        both.insert(both.end(), b.begin(), b.end());
                        all.push_back(both);
                    }
        return cuts_of[n] = all;
    };
    std::map<uint32_t, double> below_of;  // Least area of the wide nodes under wide node n.
    std::function<double(uint32_t)> below = [&](uint32_t n) {
        if (auto it = below_of.find(n); it != below_of.end()) return it->second;
        double best = std::numeric_limits<double>::infinity();
        for (const Cut& a : cuts(nodes[n].first))
            for (const Cut& b : cuts(nodes[n].first + 1)) {
                if (a.size() + b.size() > 8) continue;
                double area = 0.0;
                for (const Cut* cut : {&a, &b})
                    for (const uint32_t c : *cut)
                        if (!nodes[c].is_leaf()) area += nodes[c].bounds.half_area() + below(c);
                best = std::min(best, area);
            }
        return below_of[n] = best;
    };
    return below(0);
}

// The collapse into wide nodes is the one of least SAH cost: the summed area of the wide nodes
// (the leaves are the binary tree's whatever the collapse) equals the least that trying every
// collapse finds.
TEST(WideBvh, TheCollapseHasTheLeastSurfaceAreaOfAnyCollapse) {
    for (const unsigned seed : {1u, 2u, 3u, 4u}) {
        const auto tris = random_soup(100 + 20 * int(seed), seed);
        const WideBvh wide(tris);
        // The binary tree WideBvh collapses: leaves of up to 8, priced as one test.
        BvhOptions options;
        options.packet_size = 8;
        options.max_leaf_size = 8;
        const BvhTree tree = build_bvh_tree(tris, options);
        ASSERT_FALSE(tree.nodes[0].is_leaf());
        // surface_cost() is the summed area of every child box of every node, each leaf's
        // weighted by its packets, over the root's: take the leaves out.
        const double root = tree.nodes[0].bounds.half_area();
        double leaves = 0.0;
        std::size_t leaf_count = 0;
        for (const BvhNode& b : tree.nodes)
            if (b.is_leaf()) {
                leaves += double(b.bounds.half_area()) * double((b.count + 3) / 4);
                ++leaf_count;
            }
        const double wide_area = wide.surface_cost() * root - leaves;
        const double least = least_wide_node_area(tree);
        EXPECT_GT(leaf_count, 12u) << seed;  // A tree to collapse, not a single node.
        EXPECT_NEAR(wide_area, least, 1e-5 * (least + root)) << "seed " << seed;
    }
}

// Sixteen leaves, one per cluster of 8 triangles along a line. Filling the root by opening its
// largest inner child makes eight nodes of two leaves under it (9 in all); the least-area
// collapse needs three: a node of eight leaves, one of two, and the root holding them with six
// more leaves.
TEST(WideBvh, FewNodesHoldManyLeaves) {
    std::vector<Triangle> tris;
    for (int cluster = 0; cluster < 16; ++cluster)
        for (const Triangle& t : random_soup(8, unsigned(cluster), 0.5f))
            tris.push_back({t.p0 + glm::vec3(10.0f * float(cluster), 0, 0),
                            t.p1 + glm::vec3(10.0f * float(cluster), 0, 0),
                            t.p2 + glm::vec3(10.0f * float(cluster), 0, 0)});
    const WideBvh wide(tris);
    EXPECT_EQ(wide.node_count(), 3u);
    expect_same_hits_as_scalar(tris, wide, 5, 2000, 0);
}

// Triangles spread over 1e20 make the upper boxes' surface areas overflow to infinity, so the
// collapses there cost the same: the plan must still make a valid tree (the fuzzer found it
// indexing a slot count of 0) that holds every triangle.
TEST(WideBvh, BoxesOfInfiniteAreaStillMakeAValidTree) {
    std::mt19937 gen(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Triangle> tris;
    for (int i = 0; i < 300; ++i) {
        const glm::vec3 c = 1e20f * glm::vec3{u(gen), u(gen), u(gen)};
        tris.push_back({c + glm::vec3{-1e14f, -1e14f, 0}, c + glm::vec3{1e14f, -1e14f, 0},
                        c + glm::vec3{0, 1e14f, 0}});
    }
    ASSERT_TRUE(std::isinf(Bvh(tris).nodes()[0].bounds.half_area()));
    const WideBvh wide(tris);
    ASSERT_GT(wide.node_count(), 1u);
    for (uint32_t i = 0; i < tris.size(); ++i) {
        const glm::vec3 centroid = (tris[i].p0 + tris[i].p1 + tris[i].p2) / 3.0f;
        const auto hit = wide.intersect(Ray{centroid + glm::vec3(0, 0, 1e15f), {0, 0, -1}});
        ASSERT_TRUE(hit) << i;
        EXPECT_EQ(hit->prim, i);
    }
}

TEST(WideBvh, LeavesShareFewPacketsAndMemoryStaysUnder64BytesPerTriangle) {
    const auto tris = random_soup(100000, 13, 0.01f);
    const WideBvh wide(tris);
    // A leaf of n triangles spans ceil(n / 4) packets; packing them leaves few lanes empty.
    EXPECT_GT(double(tris.size()) / (4.0 * double(wide.packet_count())), 0.85);
    EXPECT_LT(wide.memory_bytes(), tris.size() * 64);
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// A ray in the plane of a box face, on the face, finds the triangle edge that lies there, for
// either sign of its zero direction component: the slab tests see 0 * inf = NaN for that face
// and must ignore it, and -0 must not pick other planes than +0 does.
TEST(WideBvh, RayAlongABoxFaceHitsTheEdgeOnItForEitherSignOfZero) {
    const std::vector<Triangle> tris = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}};
    const WideBvh wide(tris);
    const Bvh scalar(tris);
    for (const float zero : {0.0f, -0.0f}) {
        const Ray ray{{1, 0.5f, 1}, {zero, 0, -1}};
        ASSERT_TRUE(intersect(tris[0], ray)) << "triangle test, zero " << zero;
        const auto w = wide.intersect(ray);
        ASSERT_TRUE(w) << "wide BVH, x direction " << zero;
        EXPECT_EQ(w->t, 1.0f);
        EXPECT_TRUE(wide.occluded(ray));
        EXPECT_TRUE(scalar.intersect(ray)) << "binary BVH, x direction " << zero;
    }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

// A ray through the edge two triangles share hits both at the same t; the lower index wins,
// whatever the order the triangles are listed or stored in.
TEST(WideBvh, ATieGoesToTheLowerTriangleIndexInEveryKernel) {
    const Triangle left{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, right{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<Triangle> tris(40, Triangle{{5, 5, 5}, {6, 5, 5}, {5, 6, 5}});  // Far away.
    for (const auto& [a, b] : {std::pair{3u, 31u}, std::pair{31u, 3u}}) {
        tris[a] = left;
        tris[b] = right;
        const WideBvh wide(tris);
        const Bvh scalar(tris);
        const Ray ray{{0.5f, 0.5f, 1}, {0, 0, -1}};  // Through the shared edge's midpoint.
        const auto w = wide.intersect(ray), s = scalar.intersect(ray);
        ASSERT_TRUE(w && s);
        EXPECT_EQ(w->prim, 3u);
        EXPECT_EQ(s->prim, 3u);
        tris[a] = tris[b] = tris[0];
    }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

/// The nearest hit by brute force: every triangle through the scalar intersector, a tie going to
/// the lower index.
std::optional<Hit> nearest_by_brute_force(const std::vector<Triangle>& tris, const Ray& ray) {
    std::optional<Hit> best;
    for (uint32_t i = 0; i < tris.size(); ++i)
        if (const auto h = intersect(tris[i], ray); h && (!best || h->t < best->t))
            best = Hit{h->t, h->u, h->v, i};
    return best;
}

// A grid of triangles in the plane z = c: every leaf's box is flat in that plane, so a ray
// enters it exactly where its hits lie, and the box's computed entry distance can round past
// the hit's t. Such a box must still be visited, or a nearer hit (or a tie's lower index) in it
// would be lost to whichever box the traversal happened to open first.
TEST(WideBvh, HitsOnTheFlatBoxesThatHoldThemAreNeverCulled) {
    std::mt19937 gen(31);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int rays = 0;
    for (int scene = 0; scene < 8; ++scene) {
        const float c = 3.1f * u(gen), step = 0.37f + 0.1f * u(gen);
        std::vector<Triangle> tris;
        const int n = 24;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const glm::vec3 p{i * step, j * step, c}, q{(i + 1) * step, j * step, c},
                    r{i * step, (j + 1) * step, c}, s{(i + 1) * step, (j + 1) * step, c};
                tris.push_back({p, q, s});
                tris.push_back({p, s, r});
            }
        const Bvh scalar(tris);
        const WideBvh wide(tris, {}, best_node_isa()), sse(tris, {}, NodeIsa::sse),
            split(tris, {.split_budget = 2.0f});
        for (int i = 0; i < 4000; ++i, ++rays) {
            // Aimed at a grid vertex (a tie of up to six triangles) or anywhere on the grid.
            std::uniform_int_distribution<int> cell(1, n - 1);
            const glm::vec3 target = i % 2 ? glm::vec3{cell(gen) * step, cell(gen) * step, c}
                                           : glm::vec3{(n * step) * (0.5f + 0.5f * u(gen)),
                                                       (n * step) * (0.5f + 0.5f * u(gen)), c};
            const glm::vec3 origin{n * step * u(gen), n * step * u(gen), c + 10 * u(gen)};
            const Ray ray{origin, glm::normalize(target - origin)};
            const auto expected = nearest_by_brute_force(tris, ray);
            for (const Accelerator* accel :
                 {static_cast<const Accelerator*>(&scalar), static_cast<const Accelerator*>(&wide),
                  static_cast<const Accelerator*>(&sse), static_cast<const Accelerator*>(&split)}) {
                const auto got = accel->intersect(ray);
                ASSERT_EQ(got.has_value(), expected.has_value())
                    << "scene " << scene << " ray " << i;
                if (!got) continue;
                ASSERT_EQ(got->prim, expected->prim) << "scene " << scene << " ray " << i;
                ASSERT_EQ(got->t, expected->t) << "scene " << scene << " ray " << i;
            }
        }
    }
    EXPECT_EQ(rays, 32000);
}

// Found by the fuzzer: a nearly flat fan at z ~ 1e-43 (subnormal), seen edge-on along -x. For the
// ray just below y = 1, an edge value's products (2^-24 times a subnormal) underflowed to 0,
// which read as "on the edge": the packet kernel, reaching the leaf through its wider boxes,
// reported a hit that the scalar BVH's tighter box culled. Such an edge is now decided in
// double, and every accelerator returns what testing every triangle returns.
TEST(WideBvh, AnEdgeValueThatUnderflowsIsDecidedExactlyInEveryKernel) {
    const glm::vec3 a{0, 0, 0}, b{1, 0, 0}, c{0x1.99999ap-1f, 0x1.ccccccp+0f, 0x1.34p-142f},
        d{0x1.333334p-1f, 1, 0x1.34p-142f}, e{0x1.0ba2e8p-1f, 0x1.fffffep+0f, 0x1.6ep-141f},
        f{0.5f, 1, 0x1.8p-141f};
    const std::vector<Triangle> tris = {{a, b, c}, {a, c, d}, {d, c, e}, {d, e, f}};
    const Bvh scalar(tris);
    const WideBvh wide(tris, {}, best_node_isa()), sse(tris, {}, NodeIsa::sse);
    int hits = 0;
    for (const float y : {0x1.fffffep-1f, 1.0f, 0x1.000002p+0f, 1.5f, 0x1.fffffcp+0f})
        for (const float z : {0x1.8p-142f, 0x1.0p-141f, 0.0f}) {
            const Ray ray{{0x1.7e3778p+2f, y, z}, {-1, 0, 0}};
            const auto expected = nearest_by_brute_force(tris, ray);
            hits += expected.has_value();
            for (const Accelerator* accel :
                 {static_cast<const Accelerator*>(&scalar), static_cast<const Accelerator*>(&wide),
                  static_cast<const Accelerator*>(&sse)}) {
                const auto got = accel->intersect(ray);
                ASSERT_EQ(got.has_value(), expected.has_value()) << "y " << y << " z " << z;
                if (!got) continue;
                EXPECT_EQ(got->prim, expected->prim) << "y " << y << " z " << z;
                EXPECT_EQ(got->t, expected->t) << "y " << y << " z " << z;
                EXPECT_EQ(got->u, expected->u) << "y " << y << " z " << z;
            }
        }
    // The fuzzer's ray passes just below the edge y = 1 of triangles 1 to 3, and misses them.
    EXPECT_FALSE(wide.intersect(Ray{{0x1.7e3778p+2f, 0x1.fffffep-1f, 0x1.8p-142f}, {-1, 0, 0}}));
    EXPECT_GT(hits, 3);
}

}  // namespace
}  // namespace glint
