#include "render/distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "render/rng.h"

namespace glint {
namespace {

constexpr float largest_below_one = 0x1.fffffep-1f;

TEST(Distribution1D, DensityFollowsTheValuesAndIntegratesToOne) {
    const std::vector<float> f = {1, 0, 3, 0, 0, 4};
    const Distribution1D d(f);
    EXPECT_FLOAT_EQ(d.integral(), 8.0f / 6.0f);
    double total = 0;
    for (int i = 0; i < d.size(); ++i) {
        const float pdf = d.pdf((float(i) + 0.5f) / 6.0f);
        EXPECT_FLOAT_EQ(pdf, f[i] / d.integral()) << "segment " << i;
        total += pdf / 6.0;
    }
    EXPECT_NEAR(total, 1.0, 1e-6);
    EXPECT_EQ(d.pdf(-0.1f), 0.0f);
    EXPECT_EQ(d.pdf(1.5f), 0.0f);
    EXPECT_EQ(d.pdf(std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(Distribution1D, SamplesLandInProportionAndNeverOnZeroSegments) {
    const std::vector<float> f = {1, 0, 3, 0, 0, 4};
    const Distribution1D d(f);
    Rng rng(7, 0, 0, 0);
    constexpr int n = 200000;
    std::vector<int> count(f.size(), 0);
    for (int k = 0; k < n; ++k) {
        const Sample1D s = d.sample(rng.next_float());
        ASSERT_GE(s.x, 0.0f);
        ASSERT_LT(s.x, 1.0f);
        ASSERT_EQ(s.index, int(s.x * 6.0f));
        ASSERT_FLOAT_EQ(s.pdf, d.pdf(s.x));
        ++count[s.index];
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double p = f[i] / 8.0;
        const double sigma = std::sqrt(n * p * (1 - p));
        EXPECT_NEAR(count[i], n * p, 5 * sigma + 1e-9) << "segment " << i;
    }
}

TEST(Distribution1D, InvertsTheCdfMonotonicallyUpToTheLastFloatBelowOne) {
    const Distribution1D d(std::vector<float>{2, 1, 0, 5});
    float last = -1.0f;
    for (int k = 0; k <= 1000; ++k) {
        const float u = std::min(float(k) / 1000.0f, largest_below_one);
        const Sample1D s = d.sample(u);
        EXPECT_GE(s.x, last) << "u " << u;
        EXPECT_LT(s.x, 1.0f);
        EXPECT_NE(s.index, 2);
        last = s.x;
    }
    // The CDF at the end of segment 0 is 2/8: u there starts segment 1.
    EXPECT_EQ(d.sample(0.25f).index, 1);
    EXPECT_NEAR(d.sample(0.125f).x, 0.125f, 1e-6f);  // Halfway through segment 0.
}

TEST(Distribution1D, AllZeroIsUniformAndBadValuesCountAsZero) {
    const Distribution1D zero(std::vector<float>{0, 0, 0, 0});
    EXPECT_EQ(zero.integral(), 0.0f);
    EXPECT_FLOAT_EQ(zero.pdf(0.3f), 1.0f);
    EXPECT_NEAR(zero.sample(0.6f).x, 0.6f, 1e-6f);

    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const Distribution1D bad(std::vector<float>{-1, nan, 2, inf});
    EXPECT_FLOAT_EQ(bad.integral(), 0.5f);
    EXPECT_EQ(bad.pdf(0.1f), 0.0f);
    EXPECT_EQ(bad.pdf(0.3f), 0.0f);
    EXPECT_FLOAT_EQ(bad.pdf(0.6f), 4.0f);
    EXPECT_EQ(bad.pdf(0.9f), 0.0f);
    EXPECT_EQ(bad.sample(0.01f).index, 2);
    EXPECT_EQ(bad.sample(0.99f).index, 2);
}

TEST(Distribution2D, CellsAreDrawnInProportionToTheirValues) {
    // 3 columns x 2 rows; the middle of row 0 is empty.
    const std::vector<float> f = {1, 0, 2, 4, 1, 4};
    const Distribution2D d(f, 3, 2);
    EXPECT_FLOAT_EQ(d.integral(), 12.0f / 6.0f);
    double total = 0;
    for (int row = 0; row < 2; ++row)
        for (int col = 0; col < 3; ++col) {
            const float pdf = d.pdf({(col + 0.5f) / 3.0f, (row + 0.5f) / 2.0f});
            EXPECT_NEAR(pdf, f[row * 3 + col] / 2.0f, 1e-5f) << col << "," << row;
            total += pdf / 6.0;
        }
    EXPECT_NEAR(total, 1.0, 1e-6);

    Rng rng(3, 0, 0, 0);
    constexpr int n = 240000;
    std::vector<int> count(f.size(), 0);
    for (int k = 0; k < n; ++k) {
        const Sample2D s = d.sample({rng.next_float(), rng.next_float()});
        ASSERT_EQ(s.col, int(s.p.x * 3.0f));
        ASSERT_EQ(s.row, int(s.p.y * 2.0f));
        ASSERT_NEAR(s.pdf, d.pdf(s.p), 1e-5f);
        ++count[s.row * 3 + s.col];
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
        const double p = f[i] / 12.0;
        EXPECT_NEAR(count[i], n * p, 5 * std::sqrt(n * p * (1 - p)) + 1e-9) << "cell " << i;
    }
}

TEST(Distribution2D, AnEmptyRowIsNeverDrawn) {
    const Distribution2D d(std::vector<float>{0, 0, 1, 3}, 2, 2);
    EXPECT_EQ(d.pdf({0.25f, 0.25f}), 0.0f);
    for (float u : {0.0f, 0.3f, 0.7f, largest_below_one}) {
        EXPECT_EQ(d.sample({0.5f, u}).row, 1);
        EXPECT_EQ(d.sample({u, 0.5f}).col, u < 0.25f ? 0 : 1);
    }
}

}  // namespace
}  // namespace glint
