#include "image/tonemap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "image/image_io.h"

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
    EXPECT_TRUE(parse_tonemap("aces", t));
    EXPECT_EQ(t, Tonemap::aces);
    EXPECT_TRUE(parse_tonemap("agx", t));
    EXPECT_EQ(t, Tonemap::agx);
    EXPECT_FALSE(parse_tonemap("filmic", t));
}

// Reference values computed in double from the published curves (Hill's ACESFitted; Wrensch's
// minimal AgX with its inset/outset matrices and 2.2 power), independently of this code.
TEST(Tonemap, AcesFittedKnownValues) {
    const glm::vec3 grey = tonemap(glm::vec3(0.18f), 0.0f, Tonemap::aces);
    EXPECT_NEAR(grey.r, 0.105591f, 2e-5f);
    EXPECT_NEAR(grey.b, 0.105590f, 2e-5f);
    EXPECT_NEAR(tonemap(glm::vec3(1.0f), 0.0f, Tonemap::aces).g, 0.619115f, 2e-5f);
    const glm::vec3 warm = tonemap({1.0f, 0.5f, 0.25f}, 0.0f, Tonemap::aces);
    EXPECT_NEAR(warm.r, 0.634990f, 2e-5f);
    EXPECT_NEAR(warm.g, 0.384600f, 2e-5f);
    EXPECT_NEAR(warm.b, 0.203160f, 2e-5f);
}

TEST(Tonemap, AgxKnownValues) {
    const glm::vec3 grey = tonemap(glm::vec3(0.18f), 0.0f, Tonemap::agx);
    EXPECT_NEAR(grey.r, 0.214467f, 2e-5f);
    EXPECT_NEAR(grey.g, 0.214533f, 2e-5f);
    EXPECT_NEAR(tonemap(glm::vec3(1.0f), 0.0f, Tonemap::agx).r, 0.589977f, 2e-5f);
    const glm::vec3 warm = tonemap({1.0f, 0.5f, 0.25f}, 0.0f, Tonemap::agx);
    EXPECT_NEAR(warm.r, 0.610114f, 2e-5f);
    EXPECT_NEAR(warm.g, 0.431149f, 2e-5f);
    EXPECT_NEAR(warm.b, 0.291676f, 2e-5f);
}

class EveryCurve : public testing::TestWithParam<Tonemap> {};

TEST_P(EveryCurve, BlackStaysBlackGreyRisesMonotonicallyAndHugeStaysInRange) {
    const Tonemap curve = GetParam();
    EXPECT_EQ(tonemap(glm::vec3(0.0f), 0.0f, curve), glm::vec3(0.0f));
    float previous = 0.0f;
    for (float v = 1e-4f; v < 1e4f; v *= 1.1f) {
        const float out = tonemap(glm::vec3(v), 0.0f, curve).g;
        ASSERT_GE(out, previous) << v;
        previous = out;
    }
    for (float huge :
         {1e30f, std::numeric_limits<float>::max(), std::numeric_limits<float>::infinity()}) {
        const glm::vec3 c = tonemap({huge, huge, 0.5f * huge}, 3.0f, curve);
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(std::isfinite(c[i])) << huge;
            EXPECT_LE(c[i], 1.0f);
            EXPECT_GE(c[i], 0.0f);
        }
        EXPECT_GT(c.r, 0.9f) << huge;  // Highlights go to white, not to black or NaN.
    }
}

std::string curve_name(const testing::TestParamInfo<Tonemap>& info) {
    switch (info.param) {
        case Tonemap::none:
            return "none";
        case Tonemap::neutral:
            return "neutral";
        case Tonemap::aces:
            return "aces";
        case Tonemap::agx:
            return "agx";
    }
    return "unknown";
}

INSTANTIATE_TEST_SUITE_P(Curves, EveryCurve,
                         testing::Values(Tonemap::none, Tonemap::neutral, Tonemap::aces,
                                         Tonemap::agx),
                         curve_name);

TEST(Tonemap, NeutralStaysTheDefault) {
    EXPECT_EQ(DisplaySettings{}.tonemap, Tonemap::neutral);
}

}  // namespace
}  // namespace glint
