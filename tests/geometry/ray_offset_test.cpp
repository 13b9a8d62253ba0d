#include "geometry/ray_offset.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

#include <cmath>
#include <random>

#include "geometry/triangle.h"

namespace glint {
namespace {

// A floor at y = 0 has an error bound of exactly 0 in y: the origin must still leave it, to the
// side the ray goes, and by a normal number (a subnormal one slows every test it meets).
TEST(RayOffset, NextFloatStepsAsNextafterDoes) {
    constexpr float inf = std::numeric_limits<float>::infinity();
    const float max = std::numeric_limits<float>::max();
    const float denorm = std::numeric_limits<float>::denorm_min();
    for (float v : {0.0f, -0.0f, denorm, -denorm, 1.0f, -1.0f, 0x1p-126f, -0x1p-126f, 3.7e12f,
                    -2.5e-30f, max, -max, inf, -inf}) {
        EXPECT_EQ(std::bit_cast<uint32_t>(next_float_up(v)),
                  std::bit_cast<uint32_t>(std::nextafter(v, inf)))
            << v;
        EXPECT_EQ(std::bit_cast<uint32_t>(next_float_down(v)),
                  std::bit_cast<uint32_t>(std::nextafter(v, -inf)))
            << v;
    }
}

TEST(RayOffset, APointOnAPlaneThroughZeroLeavesItByANormalNumber) {
    const Triangle floor{{-1, 0, -1}, {1, 0, -1}, {0, 0, 1}};
    const glm::vec3 p{0.25f, 0, 0.1f}, n{0, 1, 0};
    for (const float side : {1.0f, -1.0f}) {
        const glm::vec3 w = glm::normalize(glm::vec3{0.3f, side, -0.2f});
        const glm::vec3 o = offset_ray_origin(p, glm::vec3(0), n, w);
        EXPECT_EQ(std::fpclassify(o.y), FP_NORMAL) << side;
        EXPECT_EQ(std::signbit(o.y), side < 0) << side;
        EXPECT_LE(std::abs(o.y), 0x1p-99f) << side;
        EXPECT_EQ(o.x, p.x);  // No normal component: untouched.
        EXPECT_EQ(o.z, p.z);
        EXPECT_FALSE(intersect(floor, Ray{o, w})) << "the floor hit itself, side " << side;
        EXPECT_TRUE(intersect(floor, Ray{o, -w})) << "the floor missed behind, side " << side;
    }
}

// Away from zero the offset is the error bound's, on the ray's side: the triangle the point
// lies on is never hit by the ray leaving it, and is hit by the ray coming back.
TEST(RayOffset, RaysLeavingARandomTriangleNeverHitIt) {
    std::mt19937 gen(41);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), b(0.0f, 1.0f);
    for (int i = 0; i < 20000; ++i) {
        const float s = std::ldexp(1.0f, int(8 * u(gen)));
        const Triangle t{s * glm::vec3{u(gen), u(gen), u(gen)},
                         s * glm::vec3{u(gen), u(gen), u(gen)},
                         s * glm::vec3{u(gen), u(gen), u(gen)}};
        float b1 = b(gen), b2 = b(gen);
        if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
        const float b0 = 1 - b1 - b2;
        const glm::vec3 p = b0 * t.p0 + b1 * t.p1 + b2 * t.p2;
        const glm::vec3 n = glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
        if (!std::isfinite(n.x)) continue;
        const glm::vec3 w = glm::normalize(glm::vec3{u(gen), u(gen), u(gen)});
        const glm::vec3 o =
            offset_ray_origin(p, barycentric_error(t.p0, t.p1, t.p2, b0, b1, b2), n, w);
        ASSERT_FALSE(intersect(t, Ray{o, w})) << "ray " << i;
        for (int a = 0; a < 3; ++a) ASSERT_NE(std::fpclassify(o[a]), FP_SUBNORMAL) << i;
    }
}

}  // namespace
}  // namespace glint
