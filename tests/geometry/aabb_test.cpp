#include "geometry/aabb.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <random>

#include "geometry/ray.h"

namespace glint {
namespace {

constexpr float inf = std::numeric_limits<float>::infinity();

TEST(Aabb, StartsEmptyAndGrows) {
    Aabb b;
    EXPECT_TRUE(b.empty());
    EXPECT_EQ(b.half_area(), 0.0f);
    b.extend(glm::vec3(1, 2, 3));
    b.extend(glm::vec3(-1, 0, 4));
    EXPECT_FALSE(b.empty());
    EXPECT_EQ(b.lo, glm::vec3(-1, 0, 3));
    EXPECT_EQ(b.hi, glm::vec3(1, 2, 4));
    EXPECT_EQ(b.half_area(), 2 * 2 + 2 * 1 + 1 * 2);
    EXPECT_EQ(b.largest_axis(), 0);
}

TEST(Aabb, SlabTestHitsMissesAndRespectsTheSegment) {
    const Aabb box{{-1, -1, -1}, {1, 1, 1}};
    const glm::vec3 o{0, 0, 5};
    const glm::vec3 inv = inverse_direction({0, 0, -1});
    EXPECT_FLOAT_EQ(slab_entry(box, o, inv, 0, inf), 4.0f);
    EXPECT_EQ(slab_entry(box, o, inv, 0, 3.9f), inf);
    EXPECT_EQ(slab_entry(box, {2, 0, 5}, inv, 0, inf), inf);
    // Origin inside: entry is t_min.
    EXPECT_FLOAT_EQ(slab_entry(box, {0, 0, 0}, inv, 0, inf), 0.0f);
}

TEST(Aabb, RayInAFacePlaneStillHitsAFlatBox) {
    // A flat box (a quad's bounds) and a ray travelling inside its plane: 0 * 1e30 = 0, not NaN.
    const Aabb flat{{-1, 0, -1}, {1, 0, 1}};
    const glm::vec3 inv = inverse_direction({1, 0, 0});
    EXPECT_FLOAT_EQ(slab_entry(flat, {-5, 0, 0}, inv, 0, inf), 4.0f);
}

TEST(Aabb, RayAlongABoxFaceIsInside) {
    const Aabb box{{-1, -1, -1}, {1, 1, 1}};
    // Origin on the y = -1 and y = +1 planes, travelling in them, with +0 and -0 components.
    for (float y : {-1.0f, 1.0f})
        for (float zero : {0.0f, -0.0f}) {
            const glm::vec3 inv = inverse_direction({1, zero, 0});
            EXPECT_FLOAT_EQ(slab_entry(box, {-5, y, 0}, inv, 0, inf), 4.0f) << y << " " << zero;
        }
    // Just outside the face: a miss.
    EXPECT_EQ(slab_entry(box, {-5, 1.0001f, 0}, inverse_direction({1, 0, 0}), 0, inf), inf);
}

// Each bound must hold the exact product (a float product is exact in double) and stay within a
// few floats of it, from huge magnitudes down to subnormals and zero.
TEST(Aabb, RoundOutwardsBracketsTheExactProductTightly) {
    std::mt19937 gen(21);
    std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
    std::uniform_int_distribution<int> exponent(-80, 60);
    for (int i = 0; i < 200000; ++i) {
        const float a = std::ldexp(mantissa(gen), exponent(gen));
        const float b = i % 100 == 0 ? 0.0f : std::ldexp(mantissa(gen), exponent(gen));
        const double exact = double(a) * double(b);
        float down, up;
        round_outwards(a * b, down, up);
        ASSERT_LE(double(down), exact) << a << " * " << b;
        ASSERT_GE(double(up), exact) << a << " * " << b;
        const double spacing = std::abs(exact) * 0x1p-22 + 0x1p-99;
        ASSERT_LE(double(up) - double(down), 2 * spacing) << a << " * " << b;
    }
}

// The offsets feed an FMA per box: a subnormal one (an origin at 0, or 1e-45 off a surface at
// 0) would make each of them take a microcode assist.
TEST(Aabb, RoundOutwardsNeverGivesASubnormal) {
    for (const float x : {0.0f, -0.0f, 1e-45f, -1e-45f, 1e-38f, 0x1p-100f, -0x1p-100f}) {
        float down, up;
        round_outwards(x, down, up);
        EXPECT_EQ(std::fpclassify(down), FP_NORMAL) << x;
        EXPECT_EQ(std::fpclassify(up), FP_NORMAL) << x;
        EXPECT_LT(down, x);
        EXPECT_GT(up, x);
    }
}

TEST(Aabb, TheFusedFormIsForRaysWithFiniteInverseDirectionsAndOffsets) {
    auto fused = [](glm::vec3 o, glm::vec3 d) {
        return fused_slab_ray(o, inverse_direction(d)).has_value();
    };
    EXPECT_TRUE(fused({1, 2, 3}, glm::normalize(glm::vec3{1, -2, 0.5f})));
    EXPECT_FALSE(fused({1, 2, 3}, {0, 0, 1}));
    EXPECT_FALSE(fused({1, 2, 3}, {-0.0f, 1, 1}));
    EXPECT_FALSE(fused({1, 2, 3}, {1e-40f, 1, 0.5f}));     // 1 / subnormal overflows.
    EXPECT_FALSE(fused({3e38f, 0, 0}, {1e-3f, 1, 0.5f}));  // origin / d overflows.
}

/// The entry and exit distances of a box in double, from the exact 1 / d.
struct ExactSlab {
    double enter, exit;
};
ExactSlab exact_slab(const Aabb& box, const Ray& ray) {
    double enter = ray.t_min, exit = ray.t_max;
    for (int a = 0; a < 3; ++a) {
        const double inv = 1.0 / double(ray.dir[a]);
        double near = (double(box.lo[a]) - ray.origin[a]) * inv;
        double far = (double(box.hi[a]) - ray.origin[a]) * inv;
        if (near > far) std::swap(near, far);
        enter = std::max(enter, near);
        exit = std::min(exit, far);
    }
    return {enter, exit};
}

// Boxes that the ray only grazes (a corner on the ray) or misses by a hair: the fused test must
// enter every box the exact test enters, with an entry distance no later than the exact one
// beyond the rounding the cull distance allows, and reject what it misses by more than that
// rounding.
TEST(Aabb, TheFusedSlabTestEntersEveryBoxTheExactTestEntersAndLittleMore) {
    std::mt19937 gen(22);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::uniform_int_distribution<int> scale(-8, 12);
    int entered = 0, missed = 0;
    for (int i = 0; i < 20000; ++i) {
        const float s = std::ldexp(1.0f, scale(gen));  // Scale-free: tiny to huge scenes.
        Ray ray{s * glm::vec3{u(gen), u(gen), u(gen)},
                glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})};
        if (i % 7 == 0) ray.t_max = s * (1.0f + u(gen));
        const std::optional<FusedSlabRay> r =
            fused_slab_ray(ray.origin, inverse_direction(ray.dir));
        ASSERT_TRUE(r);
        Aabb boxes[8];
        for (int k = 0; k < 8; ++k) {
            // A box with one corner on the ray (its rounding puts it just in or just out),
            // nudged off by 0, 1 or many ulps.
            const glm::vec3 touch = ray.origin + (s * (1.5f + u(gen))) * ray.dir;
            const glm::vec3 size = s * 0.1f * glm::vec3{1 + u(gen), 1 + u(gen), 1 + u(gen)};
            const int axis = k % 3;
            const float nudge = k < 3 ? 0.0f : float(k - 3) * 4e-7f * s * (k % 2 ? 1 : -1);
            Aabb& b = boxes[k];
            for (int a = 0; a < 3; ++a) {
                const bool low = (a + k) % 2 == 0;
                float at = touch[a] + (a == axis ? nudge : 0.0f);
                b.lo[a] = low ? at : at - size[a];
                b.hi[a] = low ? at + size[a] : at;
            }
        }
        for (int k = 0; k < 8; ++k) {
            const ExactSlab e = exact_slab(boxes[k], ray);
            const float enter = fused_slab_entry(boxes[k], *r, ray.t_min, ray.t_max);
            // The fused form errs by a few ulps of origin / d too, not only of t.
            double offset = 0;
            for (int a = 0; a < 3; ++a)
                offset = std::max(offset, std::abs(double(ray.origin[a]) / ray.dir[a]));
            const double slack = 1e-5 * std::max(std::abs(e.enter), double(s)) + 1e-6 * offset;
            if (e.enter <= e.exit) {
                ++entered;
                ASSERT_NE(enter, inf) << "ray " << i << " box " << k;
                ASSERT_LE(double(enter), e.enter * (1 + 4e-7) + 1e-30) << "ray " << i;
            } else if (e.enter > e.exit + slack) {
                ++missed;
                ASSERT_EQ(enter, inf) << "ray " << i << " box " << k;
            }
        }
    }
    EXPECT_GT(entered, 20000);  // Both kinds of box really occur.
    EXPECT_GT(missed, 10000);
}

}  // namespace
}  // namespace glint
