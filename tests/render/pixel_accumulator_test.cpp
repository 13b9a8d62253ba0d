#include "render/pixel_accumulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace glint {
namespace {

TEST(PixelAccumulator, ConstantSamplesHaveZeroVariance) {
    PixelAccumulator acc;
    for (int i = 0; i < 100; ++i) acc.add({0.3f, 0.5f, 7.0f}, 1.0f, {0.1f, 0.2f, 0.3f}, 1.0f);
    EXPECT_NEAR(acc.mean().r, 0.3f, 1e-6f);
    EXPECT_EQ(acc.mean().b, 7.0f);
    EXPECT_EQ(acc.variance_of_mean(), glm::dvec4(0.0));
    EXPECT_EQ(acc.taken(), 100u);
    EXPECT_FLOAT_EQ(acc.coverage(), 1.0f);
    EXPECT_NEAR(acc.albedo().g, 0.2f, 1e-6f);
}

TEST(PixelAccumulator, VarianceOfTheMeanOfAKnownSet) {
    // 1, 2, 3, 4: sample variance 5/3 (unbiased), so the mean's variance is 5/12.
    PixelAccumulator acc;
    for (float v : {1.0f, 2.0f, 3.0f, 4.0f}) acc.add({v, 2.0f * v, 0.0f}, 0.0f, {}, 1.0f);
    const glm::dvec4 var = acc.variance_of_mean();
    EXPECT_NEAR(var.r, 5.0 / 12.0, 1e-12);
    EXPECT_NEAR(var.g, 4.0 * 5.0 / 12.0, 1e-12);
    EXPECT_EQ(var.b, 0.0);
    // Luminance is linear: Var(Y) = (0.2126 + 2 * 0.7152)^2 Var(v).
    EXPECT_NEAR(var.w, std::pow(0.2126 + 2 * 0.7152, 2) * 5.0 / 12.0, 1e-6);
    EXPECT_FLOAT_EQ(acc.mean().r, 2.5f);
    EXPECT_FLOAT_EQ(acc.coverage(), 0.0f);
}

TEST(PixelAccumulator, MatchesTwoPassVarianceOnLargeOffsetSamples) {
    // Values near 1000 with unit noise: naive sum-of-squares in float would lose all of it.
    std::mt19937 gen(7);
    std::normal_distribution<float> noise(1000.0f, 1.0f);
    std::vector<double> v;
    PixelAccumulator acc;
    for (int i = 0; i < 10000; ++i) {
        v.push_back(noise(gen));
        acc.add(glm::vec3(float(v.back())), 1.0f, {}, 1.0f);
    }
    double mean = 0.0, m2 = 0.0;
    for (double x : v) mean += x / double(v.size());
    for (double x : v) m2 += (x - mean) * (x - mean);
    const double expected = m2 / double(v.size() - 1) / double(v.size());
    EXPECT_NEAR(acc.variance_of_mean().r / expected, 1.0, 1e-9);
    EXPECT_NEAR(acc.variance_of_mean().r, 1e-4, 1e-5);  // sigma^2 / n.
}

TEST(PixelAccumulator, FewerThanTwoSamplesIsUnknownVariance) {
    PixelAccumulator acc;
    EXPECT_EQ(acc.mean(), glm::vec3(0.0f));
    acc.add(glm::vec3(1.0f), 1.0f, {}, 1.0f);
    EXPECT_TRUE(std::isinf(acc.variance_of_mean().r));
    acc.drop();
    EXPECT_EQ(acc.taken(), 2u);
    EXPECT_EQ(acc.kept(), 1u);
    EXPECT_TRUE(std::isinf(acc.variance_of_mean().r));
}

TEST(PixelAccumulator, SignedWeightsGiveTheRatioEstimateAndItsDeltaVariance) {
    const std::vector<std::pair<float, float>> samples{{1.0f, 1.0f}, {3.0f, 1.0f}, {2.0f, -1.0f},
                                                       {5.0f, 1.0f}, {4.0f, 1.0f}, {0.5f, -1.0f}};
    PixelAccumulator acc;
    for (auto [l, w] : samples) acc.add(glm::vec3(l), 1.0f, glm::vec3(l), w);
    // Two-pass reference: R = sum(w l) / sum(w); Var(R) = Var(w l - R w) / (n mean(w)^2).
    const double n = double(samples.size());
    double sa = 0, sb = 0;
    for (auto [l, w] : samples) sa += double(w) * l, sb += w;
    const double r = sa / sb;
    double ss = 0;
    for (auto [l, w] : samples) ss += std::pow(double(w) * l - r * w, 2);
    const double expected = ss / (n - 1) / (n * std::pow(sb / n, 2));
    EXPECT_NEAR(acc.mean().r, r, 1e-6);
    EXPECT_NEAR(acc.albedo().r, r, 1e-6);
    EXPECT_FLOAT_EQ(acc.coverage(), 1.0f);
    EXPECT_NEAR(acc.variance_of_mean().r, expected, 1e-9);
    EXPECT_NEAR(acc.mean_luminance(), r, 1e-6);
}

TEST(PixelAccumulator, WeightsSummingToZeroFallBackToThePlainMean) {
    PixelAccumulator acc;
    acc.add(glm::vec3(1.0f), 1.0f, {}, 1.0f);
    acc.add(glm::vec3(3.0f), 0.0f, {}, -1.0f);
    EXPECT_FLOAT_EQ(acc.mean().r, 2.0f);
    EXPECT_FLOAT_EQ(acc.coverage(), 0.5f);
    EXPECT_TRUE(std::isfinite(acc.variance_of_mean().r));
}

}  // namespace
}  // namespace glint
