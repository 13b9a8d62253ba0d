#include "geometry/triangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <random>

namespace glint {
namespace {

const Triangle unit{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};

// Both intersectors, so every hand-made case checks the oracle and the production version.
struct Both {
    std::optional<TriangleHit> ref, fast;
};
Both both(const Triangle& tri, const Ray& ray) {
    return {intersect_reference(tri, ray), intersect(tri, ray)};
}

TEST(Triangle, CentreHitGivesDistanceAndBarycentrics) {
    const Ray ray{{0.25f, 0.25f, 2.0f}, {0, 0, -1}};
    for (auto h : {both(unit, ray).ref, both(unit, ray).fast}) {
        ASSERT_TRUE(h);
        EXPECT_NEAR(h->t, 2.0f, 1e-6f);
        EXPECT_NEAR(h->u, 0.25f, 1e-6f);
        EXPECT_NEAR(h->v, 0.25f, 1e-6f);
    }
}

TEST(Triangle, MissOutsideEachEdge) {
    for (glm::vec3 target :
         {glm::vec3(-0.1f, 0.5f, 0), glm::vec3(0.5f, -0.1f, 0), glm::vec3(0.6f, 0.6f, 0)}) {
        const Ray ray{target + glm::vec3(0, 0, 1), {0, 0, -1}};
        auto [ref, fast] = both(unit, ray);
        EXPECT_FALSE(ref);
        EXPECT_FALSE(fast);
    }
}

TEST(Triangle, EdgesAndVerticesAreInclusive) {
    for (glm::vec3 target : {glm::vec3(0.5f, 0, 0), glm::vec3(0, 0.5f, 0), glm::vec3(0.5f, 0.5f, 0),
                             glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}) {
        const Ray ray{target + glm::vec3(0, 0, 1), {0, 0, -1}};
        auto [ref, fast] = both(unit, ray);
        EXPECT_TRUE(ref) << target.x << "," << target.y;
        EXPECT_TRUE(fast) << target.x << "," << target.y;
    }
}

TEST(Triangle, RayInThePlaneIsAMiss) {
    const Ray ray{{-1, 0.2f, 0}, {1, 0, 0}};
    auto [ref, fast] = both(unit, ray);
    EXPECT_FALSE(ref);
    EXPECT_FALSE(fast);
}

TEST(Triangle, BackFaceIsHitWithTheSameBarycentrics) {
    const Ray front{{0.2f, 0.3f, 1}, {0, 0, -1}};
    const Ray back{{0.2f, 0.3f, -1}, {0, 0, 1}};
    auto f = intersect(unit, front), b = intersect(unit, back);
    ASSERT_TRUE(f);
    ASSERT_TRUE(b);
    EXPECT_NEAR(f->u, b->u, 1e-6f);
    EXPECT_NEAR(f->v, b->v, 1e-6f);
    EXPECT_NEAR(b->t, 1.0f, 1e-6f);
}

TEST(Triangle, SegmentLimitsAreRespected) {
    Ray ray{{0.25f, 0.25f, 2.0f}, {0, 0, -1}};
    ray.t_max = 1.999f;
    EXPECT_FALSE(intersect(unit, ray));
    EXPECT_FALSE(intersect_reference(unit, ray));
    ray.t_max = 2.001f;
    EXPECT_TRUE(intersect(unit, ray));
    ray.t_min = 2.001f;
    ray.t_max = 10.0f;
    EXPECT_FALSE(intersect(unit, ray));
    EXPECT_FALSE(intersect_reference(unit, ray));
    // Behind the origin.
    const Ray behind{{0.25f, 0.25f, -1.0f}, {0, 0, -1}};
    EXPECT_FALSE(intersect(unit, behind));
    EXPECT_FALSE(intersect_reference(unit, behind));
}

TEST(Triangle, DegenerateTrianglesAreMissed) {
    const Triangle line{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}};
    const Triangle point{{1, 1, 0}, {1, 1, 0}, {1, 1, 0}};
    for (const Triangle& t : {line, point}) {
        const Ray ray{{1, 1, 1}, {0, 0, -1}};
        auto [ref, fast] = both(t, ray);
        EXPECT_FALSE(ref);
        EXPECT_FALSE(fast);
    }
}

TEST(Triangle, NanRaysAndTrianglesAreMissed) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Ray nan_dir{{0.25f, 0.25f, 1}, {nan, 0, -1}};
    const Ray nan_origin{{nan, 0.25f, 1}, {0, 0, -1}};
    const Triangle nan_tri{{0, 0, 0}, {nan, 0, 0}, {0, 1, 0}};
    EXPECT_FALSE(intersect(unit, nan_dir));
    EXPECT_FALSE(intersect(unit, nan_origin));
    EXPECT_FALSE(intersect(nan_tri, Ray{{0.1f, 0.1f, 1}, {0, 0, -1}}));
    EXPECT_FALSE(intersect_reference(unit, nan_dir));
    EXPECT_FALSE(intersect_reference(nan_tri, Ray{{0.1f, 0.1f, 1}, {0, 0, -1}}));
}

TEST(Triangle, ResultDoesNotDependOnSceneScale) {
    std::mt19937 gen(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        const Triangle t{
            {u(gen), u(gen), u(gen)}, {u(gen), u(gen), u(gen)}, {u(gen), u(gen), u(gen)}};
        const glm::vec3 o{u(gen) * 3, u(gen) * 3, u(gen) * 3};
        const glm::vec3 aim =
            (t.p0 + t.p1 + t.p2) / 3.0f + 0.3f * glm::vec3{u(gen), u(gen), u(gen)};
        const glm::vec3 d = glm::normalize(aim - o);
        const auto base = intersect(t, Ray{o, d});
        hits += base.has_value();
        for (float s : {1e-4f, 1e4f}) {
            const Triangle ts{t.p0 * s, t.p1 * s, t.p2 * s};
            const auto scaled = intersect(ts, Ray{o * s, d});
            ASSERT_EQ(base.has_value(), scaled.has_value()) << "case " << i << " scale " << s;
            if (base) {
                EXPECT_NEAR(scaled->t / s, base->t, 1e-4f * (1 + base->t));
                EXPECT_NEAR(scaled->u, base->u, 1e-4f);
                EXPECT_NEAR(scaled->v, base->v, 1e-4f);
            }
        }
    }
    EXPECT_GT(hits, 5000);  // The cases really exercise hits.
}

TEST(Triangle, SmallTriangleFarAwayKeepsItsPrecision) {
    // A 1 cm triangle seen from 100 m: the plain 3x3 form loses (distance / size)^2 = 1e8 in
    // relative precision here and misclassifies rays; the ray-sheared form loses only 1e4.
    const Triangle tiny{{100.0f, 0, 0}, {100.01f, 0, 0}, {100.0f, 0.01f, 0}};
    const glm::vec3 origin{0, 0, 100.0f};
    for (float a : {0.2f, 0.33f, 0.5f}) {
        const glm::vec3 target = tiny.p0 + a * (tiny.p1 - tiny.p0) + 0.3f * (tiny.p2 - tiny.p0);
        const Ray ray{origin, glm::normalize(target - origin)};
        const auto hit = intersect(tiny, ray);
        ASSERT_TRUE(hit) << a;
        EXPECT_NEAR(hit->u, a, 0.01f);
        EXPECT_NEAR(hit->v, 0.3f, 0.01f);
        EXPECT_NEAR(hit->t, glm::length(target - origin), 1e-3f);
    }
}

TEST(Triangle, GrazingRayAlongAnEdgeIsNotHitAtTheOrigin) {
    // The ray runs along the edge (p1, p2), almost in the triangle's plane, and passes exactly
    // through p2. Computing t as Dt / D0 (from the normal) divided two tiny, noisy numbers and
    // reported a hit at t ~ 0, behind every corner. The only hit is the vertex p2 at its
    // distance; t as the barycentric mix of the corners' distances cannot leave their range.
    const Triangle t{{-0.392847f, 1.707107f, 0.587938f}, {1.22e-16f, 0, 3e-32f}, {0, 2, 0}};
    for (float y : {-0.1f, -0.5f, -1.0f, -2.0f, -10.0f}) {
        const auto hit = intersect(t, Ray{{0, y, 0}, {0, 1, 0}});
        ASSERT_TRUE(hit) << y;  // Vertices are inclusive.
        EXPECT_FLOAT_EQ(hit->t, 2.0f - y) << y;
        EXPECT_FLOAT_EQ(hit->v, 1.0f) << y;
    }
}

TEST(Triangle, ARayLeavingItsOwnTriangleAtZeroIsNotHitThere) {
    // A tiny triangle in the plane z = 0 (from MetalRoughSpheres): a ray leaving it is offset by
    // one subnormal in z, and its t on the triangle underflows to -0 or +0, which a segment from
    // 0 must not take; beyond the origin, and from a later start, the same t is still a hit.
    const Triangle t{{-0.000895751989f, 0.0064804689f, 0},
                     {-0.000898559578f, 0.00649096677f, 0},
                     {-0.000913330121f, 0.00649096677f, 0}};
    const glm::vec3 origin{-0.000900284562f, 0.00648631807f, 1.40129846e-45f};
    for (const glm::vec3 dir : {glm::vec3{-0.303295195f, 0.133364946f, 0.943517804f},
                                glm::vec3{0.713680387f, -0.107754976f, 0.692133784f}}) {
        EXPECT_FALSE(intersect(t, Ray{origin, dir})) << dir.x;
        EXPECT_FALSE(intersect(t, Ray{origin, -dir})) << "backwards, " << dir.x;  // t ~ +1e-45.
        const auto back = intersect(t, Ray{origin + dir, -dir});
        ASSERT_TRUE(back) << dir.x;
        EXPECT_NEAR(back->t, 1.0f, 1e-6f);
    }
    // A segment that starts where the hit is still takes it: only a start at 0 is excluded.
    const glm::vec3 centre = (t.p0 + t.p1 + t.p2) / 3.0f;
    const auto from_one = intersect(t, Ray{centre + glm::vec3{0, 0, 1}, {0, 0, -1}, 1.0f});
    ASSERT_TRUE(from_one);
    EXPECT_EQ(from_one->t, 1.0f);
}

TEST(Triangle, AnEdgeValueThatUnderflowsDoesNotPutTheRayOnTheEdge) {
    // Nearly flat, at z ~ 1e-43 (subnormal), seen edge-on along -x. Just below its edge y = 1
    // the edge value's products are 2^-24 times a subnormal, which underflows to 0 in float:
    // the ray read as on that (inclusive) edge and hit. Decided in double, it misses; just
    // above the edge, inside, it still hits, between the corners' distances.
    const Triangle t{{0x1.333334p-1f, 1, 0x1.34p-142f},
                     {0x1.0ba2e8p-1f, 0x1.fffffep+0f, 0x1.6ep-141f},
                     {0.5f, 1, 0x1.8p-141f}};
    const float x = 0x1.7e3778p+2f, z = 0x1.8p-142f;
    auto [ref, fast] = both(t, Ray{{x, 0x1.fffffep-1f, z}, {-1, 0, 0}});
    EXPECT_FALSE(ref);
    EXPECT_FALSE(fast);
    const auto inside = intersect(t, Ray{{x, 0x1.000002p+0f, z}, {-1, 0, 0}});
    ASSERT_TRUE(inside);
    EXPECT_GE(inside->t, x - 0x1.333334p-1f);
    EXPECT_LE(inside->t, x - 0.5f);
    EXPECT_GE(inside->u, 0.0f);
    EXPECT_GE(inside->v, 0.0f);
}

/// Distance of barycentrics from the triangle's boundary.
double boundary_distance(const TriangleHit& h) {
    return std::min({double(h.u), double(h.v), 1.0 - double(h.u) - double(h.v)});
}

TEST(Triangle, ProductionAgreesWithReferenceOnAMillionRandomCases) {
    std::mt19937 gen(12345);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits = 0, disagreements = 0;
    constexpr int cases = 1'000'000;
    for (int i = 0; i < cases; ++i) {
        const Triangle t{
            {u(gen), u(gen), u(gen)}, {u(gen), u(gen), u(gen)}, {u(gen), u(gen), u(gen)}};
        // Aim near the triangle so about half of the rays hit.
        const float a = 1.3f * (u(gen) + 1) * 0.5f - 0.15f, b = 1.3f * (u(gen) + 1) * 0.5f - 0.15f;
        const glm::vec3 target = t.p0 + a * (t.p1 - t.p0) + b * (t.p2 - t.p0) * (1 - a);
        const glm::vec3 origin{u(gen) * 4, u(gen) * 4, u(gen) * 4};
        Ray ray{origin, glm::normalize(target - origin)};
        ray.t_min = (i % 7 == 0) ? 0.5f : 0.0f;
        ray.t_max = (i % 11 == 0) ? 3.0f : std::numeric_limits<float>::infinity();
        const auto ref = intersect_reference(t, ray);
        const auto fast = intersect(t, ray);
        hits += ref.has_value();
        // Float results are as good as the problem's conditioning allows: scale tolerances by
        // kappa = |Q| |B| |C| / |D0|, large for rays grazing the plane or sliver triangles.
        const glm::dvec3 B = glm::dvec3(t.p1 - t.p0), C = glm::dvec3(t.p2 - t.p0);
        const glm::dvec3 Q(ray.dir);
        const double kappa = glm::length(Q) * glm::length(B) * glm::length(C) /
                             std::abs(glm::dot(Q, glm::cross(B, C)));
        const float tol = float(1e-5 * std::max(1.0, kappa));
        if (ref.has_value() != fast.has_value()) {
            // Only cases within rounding of an edge or a t limit may differ.
            const TriangleHit& h = ref ? *ref : *fast;
            const bool near_edge = boundary_distance(h) < tol;
            const bool near_limit =
                std::abs(h.t - ray.t_min) < 1e-4f || std::abs(h.t - ray.t_max) < 1e-4f;
            ASSERT_TRUE(near_edge || near_limit)
                << "case " << i << ": reference " << (ref ? "hit" : "miss") << ", t " << h.t
                << " u " << h.u << " v " << h.v << " kappa " << kappa;
            ++disagreements;
            continue;
        }
        if (ref) {
            // t is a mix of the corners' distances along the ray with barycentric weights, so
            // its error is 1e-6 relative plus the weights' error times the triangle's extent in
            // depth; without the second term only grazing rays are off, by kappa ulps.
            const glm::dvec3 dz{glm::dot(glm::dvec3(t.p0 - origin), Q),
                                glm::dot(glm::dvec3(t.p1 - origin), Q),
                                glm::dot(glm::dvec3(t.p2 - origin), Q)};
            const double depth = std::max({dz.x, dz.y, dz.z}) - std::min({dz.x, dz.y, dz.z});
            ASSERT_NEAR(fast->t, ref->t, 1e-5 * (ref->t + std::max(1.0, kappa) * depth))
                << "case " << i << " kappa " << kappa;
            ASSERT_NEAR(fast->u, ref->u, tol) << "case " << i;
            ASSERT_NEAR(fast->v, ref->v, tol) << "case " << i;
        }
    }
    EXPECT_GT(hits, cases / 4);
    EXPECT_LT(disagreements, cases / 10000);
}

TEST(Triangle, SharedEdgesAndVerticesAreWatertight) {
    // A fan of triangles around a shared centre vertex, in a random plane: rays aimed exactly at
    // points of the shared edges and at the centre must hit at least one triangle.
    std::mt19937 gen(99);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int rays = 0;
    for (int fan = 0; fan < 200; ++fan) {
        const glm::vec3 centre{u(gen), u(gen), u(gen)};
        const glm::vec3 axis_a = glm::normalize(glm::vec3{u(gen), u(gen), u(gen)});
        const glm::vec3 axis_b =
            glm::normalize(glm::cross(axis_a, glm::vec3{u(gen), u(gen), u(gen)}));
        constexpr int spokes = 7;
        std::vector<glm::vec3> rim;
        for (int k = 0; k < spokes; ++k) {
            const float angle = 2.0f * 3.14159265f * (k + 0.3f * u(gen)) / spokes;
            rim.push_back(centre + (0.5f + 0.4f * u(gen)) *
                                       (std::cos(angle) * axis_a + std::sin(angle) * axis_b));
        }
        std::vector<Triangle> tris;
        for (int k = 0; k < spokes; ++k)
            tris.push_back(Triangle{centre, rim[k], rim[(k + 1) % spokes]});
        for (int r = 0; r < 500; ++r) {
            const glm::vec3 origin{u(gen) * 5, u(gen) * 5, u(gen) * 5};
            const int k = r % spokes;
            // Exactly a float point on the spoke (centre, rim[k]), or the centre itself.
            const float s = r % 5 == 0 ? 0.0f : 0.5f * (u(gen) + 1);
            const glm::vec3 target = centre + s * (rim[k] - centre);
            const Ray ray{origin, glm::normalize(target - origin)};
            bool any = false;
            for (const auto& t : tris) any = any || intersect(t, ray).has_value();
            ASSERT_TRUE(any) << "fan " << fan << " ray " << r << " escaped";
            ++rays;
        }
    }
    EXPECT_EQ(rays, 100000);
}

}  // namespace
}  // namespace glint
