#include "image/tonemap.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

TEST(Tonemap, NoneClipsAndAppliesExposure) {
    EXPECT_EQ(tonemap({0.25f, 0.5f, 2.0f}, 0.0f, Tonemap::none), glm::vec3(0.25f, 0.5f, 1.0f));
    EXPECT_EQ(tonemap({0.25f, 0.5f, 2.0f}, 1.0f, Tonemap::none), glm::vec3(0.5f, 1.0f, 1.0f));
    EXPECT_EQ(tonemap({-1.0f, 0.0f, 0.0f}, 0.0f, Tonemap::none), glm::vec3(0.0f));
}

TEST(Tonemap, NeutralKeepsMidtonesAndCompressesHighlights) {
    // Below the compression start (0.76) colours pass through, less the 0.04 offset.
    const glm::vec3 mid = tonemap({0.5f, 0.3f, 0.2f}, 0.0f, Tonemap::neutral);
    EXPECT_NEAR(mid.r, 0.46f, 1e-6f);
    EXPECT_NEAR(mid.g, 0.26f, 1e-6f);
    EXPECT_NEAR(mid.b, 0.16f, 1e-6f);
    // Black stays black; highlights stay below 1 and keep their order.
    EXPECT_EQ(tonemap(glm::vec3(0.0f), 0.0f, Tonemap::neutral), glm::vec3(0.0f));
    const glm::vec3 a = tonemap(glm::vec3(2.0f), 0.0f, Tonemap::neutral);
    const glm::vec3 b = tonemap(glm::vec3(8.0f), 0.0f, Tonemap::neutral);
    EXPECT_LT(a.r, b.r);
    EXPECT_LT(b.r, 1.0f);
    EXPECT_GT(a.r, 0.8f);
}

TEST(Tonemap, ParsesNames) {
    Tonemap t;
    EXPECT_TRUE(parse_tonemap("none", t));
    EXPECT_EQ(t, Tonemap::none);
    EXPECT_TRUE(parse_tonemap("neutral", t));
    EXPECT_EQ(t, Tonemap::neutral);
    EXPECT_FALSE(parse_tonemap("aces", t));
}

}  // namespace
}  // namespace glint
