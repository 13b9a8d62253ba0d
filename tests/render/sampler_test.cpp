#include "render/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace glint {
namespace {

// The first eight points of Sobol's first two dimensions in index order (not Gray-code order):
// van der Corput's radical inverse, and the XOR of the direction numbers 1/2, 3/4, 5/8 of the
// index's set bits (Pascal's triangle mod 2).
TEST(Sobol, TheFirstPointsAreTheTextbookOnes) {
    const double x[8] = {0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875};
    const double y[8] = {0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875};
    for (uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(sobol::reverse_bits(i) * 0x1p-32, x[i]) << i;
        EXPECT_EQ(sobol::second_dimension(i) * 0x1p-32, y[i]) << i;
    }
}

TEST(Sobol, TheScrambleIsABijectionThatKeepsAlignedIntervals) {
    // On 8-bit prefixes: 256 distinct values, and each interval of width 2^-k maps onto one.
    for (const uint32_t seed : {0u, 1u, 0xdeadbeefu}) {
        std::set<uint32_t> images;
        for (uint32_t i = 0; i < 256; ++i)
            images.insert(sobol::nested_uniform_scramble(i << 24, seed) >> 24);
        EXPECT_EQ(images.size(), 256u) << seed;
        for (int k = 1; k <= 8; ++k) {
            const uint32_t shift = 32 - k;
            for (uint32_t i = 0; i < 256; ++i) {
                const uint32_t a = i << 24, b = a | 0x00ffffffu;  // Same interval of width 2^-8.
                EXPECT_EQ(sobol::nested_uniform_scramble(a, seed) >> shift,
                          sobol::nested_uniform_scramble(b, seed) >> shift);
            }
        }
    }
}

/// Each of n = 2^k samples of one pixel in its own interval of width 1/n.
void expect_stratified_1d(const std::vector<float>& u) {
    const std::size_t n = u.size();
    std::vector<int> count(n, 0);
    for (float x : u) {
        ASSERT_GE(x, 0.0f);
        ASSERT_LT(x, 1.0f);
        ++count[std::size_t(x * float(n))];
    }
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(count[i], 1) << "interval " << i;
}

TEST(Sampler, EachPixelsSamplesFillEveryIntervalOnceIn1D) {
    for (const uint32_t n : {16u, 64u})
        for (const uint32_t dim : {0u, 1u, 7u, Sampler::stratified_dimensions - 1}) {
            SCOPED_TRACE(testing::Message() << n << " samples, dimension " << dim);
            std::vector<float> u;
            for (uint32_t s = 0; s < n; ++s) u.push_back(Sampler(5, 17, 3, s).get_1d(dim));
            expect_stratified_1d(u);
        }
}

// A (0, k, 2)-net: for n = 2^k points, every elementary box 2^-a by 2^-(k-a) holds one point.
TEST(Sampler, EachPixelsSamplesAreA02NetIn2D) {
    const int k = 6;
    const uint32_t n = 1u << k;
    for (const uint32_t dim : {0u, 1u, 2u, Sampler::stratified_dimensions - 1}) {
        std::vector<glm::vec2> p;
        for (uint32_t s = 0; s < n; ++s) p.push_back(Sampler(9, 4, 250, s).get_2d(dim));
        for (int a = 0; a <= k; ++a) {
            const uint32_t cols = 1u << a, rows = 1u << (k - a);
            std::vector<int> count(n, 0);
            for (const glm::vec2& q : p)
                ++count[uint32_t(q.y * float(rows)) * cols + uint32_t(q.x * float(cols))];
            for (uint32_t i = 0; i < n; ++i)
                ASSERT_EQ(count[i], 1) << "dimension " << dim << ", boxes " << cols << "x" << rows;
        }
    }
}

// Unbiased and independent: over many pixels, a dimension's mean is 1/2 and two dimensions
// (1D with 1D, 1D with 2D, x with y) are uncorrelated; different pixels see different points.
TEST(Sampler, PixelsAndDimensionsAreIndependentAndUniform) {
    const int pixels = 4096;
    double mean = 0, xy = 0, a_b = 0, a_p = 0;
    std::set<float> firsts;
    for (int i = 0; i < pixels; ++i) {
        Sampler s(1, uint32_t(i % 64), uint32_t(i / 64), 3);
        const float a = s.get_1d(0), b = s.get_1d(1);
        const glm::vec2 p = s.get_2d(0);
        firsts.insert(a);
        mean += a;
        xy += (p.x - 0.5) * (p.y - 0.5);
        a_b += (a - 0.5) * (b - 0.5);
        a_p += (a - 0.5) * (p.x - 0.5);
    }
    // Means of products of two independent uniforms: 0 +- 1/12 / sqrt(4096) ~ 0.0013.
    EXPECT_NEAR(mean / pixels, 0.5, 0.015);
    EXPECT_NEAR(xy / pixels, 0.0, 0.006);
    EXPECT_NEAR(a_b / pixels, 0.0, 0.006);
    EXPECT_NEAR(a_p / pixels, 0.0, 0.006);
    EXPECT_GT(firsts.size(), 4000u);
}

TEST(Sampler, AValueDependsOnlyOnSeedPixelSampleAndDimension) {
    Sampler a(7, 1, 2, 3), b(7, 1, 2, 3);
    EXPECT_EQ(a.get_2d(4), b.get_2d(4));
    EXPECT_EQ(a.get_1d(4), b.get_1d(4));
    EXPECT_NE(a.get_1d(4), Sampler(8, 1, 2, 3).get_1d(4));
    EXPECT_NE(a.get_1d(4), Sampler(7, 2, 1, 3).get_1d(4));
    EXPECT_NE(a.get_1d(4), a.get_1d(5));
}

// Past the stratified dimensions the values are the sample's PCG stream, in the order drawn.
TEST(Sampler, DeeperDimensionsDrawFromTheSamplesStream) {
    Sampler s(7, 1, 2, 3);
    Rng rng(7, 1, 2, 3);
    EXPECT_EQ(s.get_1d(Sampler::stratified_dimensions), rng.next_float());
    const float x = rng.next_float(), y = rng.next_float();
    EXPECT_EQ(s.get_2d(Sampler::stratified_dimensions + 5), glm::vec2(x, y));
    EXPECT_EQ(s.incidental().next_float(), rng.next_float());
}

}  // namespace
}  // namespace glint
