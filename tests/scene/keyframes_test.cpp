#include "scene/keyframes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace glint {
namespace {

using Values = std::vector<double>;

Keyframes keys(std::vector<float> times, std::vector<float> values, std::size_t width,
               Interpolation interpolation, bool quaternion = false) {
    return {std::move(times), std::move(values), width, interpolation, quaternion};
}

void expect_near(const Values& actual, const Values& expected, double tol = 1e-12) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], tol) << i;
}

// Keys at 0, 1 and 3 s: intervals of 1 and 2 s.
const Keyframes linear3 = keys({0, 1, 3}, {0, 0, 0, 2, 4, 6, 6, 4, 0}, 3, Interpolation::linear);

TEST(Keyframes, LinearAtKeys) {
    EXPECT_EQ(sample(linear3, 0.0), (Values{0, 0, 0}));
    EXPECT_EQ(sample(linear3, 1.0), (Values{2, 4, 6}));
    EXPECT_EQ(sample(linear3, 3.0), (Values{6, 4, 0}));
}

TEST(Keyframes, LinearBetweenKeys) {
    EXPECT_EQ(sample(linear3, 0.5), (Values{1, 2, 3}));
    EXPECT_EQ(sample(linear3, 2.0), (Values{4, 4, 3}));
    EXPECT_EQ(sample(linear3, 2.5), (Values{5, 4, 1.5}));
}

TEST(Keyframes, ClampedBeforeTheFirstAndAfterTheLastKey) {
    const Keyframes late = keys({1, 2}, {5, 7}, 1, Interpolation::linear);
    EXPECT_EQ(sample(late, 0.0), (Values{5}));
    EXPECT_EQ(sample(late, -3.0), (Values{5}));
    EXPECT_EQ(sample(late, 2.0), (Values{7}));
    EXPECT_EQ(sample(late, 100.0), (Values{7}));
}

TEST(Keyframes, StepHoldsEachKeyUntilTheNext) {
    const Keyframes step = keys({0, 1, 2}, {1, 5, 9}, 1, Interpolation::step);
    EXPECT_EQ(sample(step, 0.0), (Values{1}));
    EXPECT_EQ(sample(step, 0.999), (Values{1}));
    EXPECT_EQ(sample(step, 1.0), (Values{5}));  // At a key's time exactly: that key.
    EXPECT_EQ(sample(step, 1.5), (Values{5}));
    EXPECT_EQ(sample(step, 2.0), (Values{9}));
    EXPECT_EQ(sample(step, 7.0), (Values{9}));
}

// Triplets (in-tangent, value, out-tangent) at 0, 1 and 3 s.
const Keyframes cubic =
    keys({0, 1, 3}, {0, 1, 2, 3, 4, -1, 5, 0, 0}, 1, Interpolation::cubic_spline);

TEST(Keyframes, CubicSplineAtKeysIsTheValueNotATangent) {
    EXPECT_EQ(sample(cubic, 0.0), (Values{1}));
    EXPECT_EQ(sample(cubic, 1.0), (Values{4}));
    EXPECT_EQ(sample(cubic, 3.0), (Values{0}));
    EXPECT_EQ(sample(cubic, -1.0), (Values{1}));
    EXPECT_EQ(sample(cubic, 9.0), (Values{0}));
}

TEST(Keyframes, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
    // p(s) = h00 v_k + h10 dt b_k + h01 v_k+1 + h11 dt a_k+1, with
    // h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2, h11 = s^3 - s^2.
    // t = 0.5: dt = 1, s = 0.5: 0.5 * 1 + 0.125 * 2 + 0.5 * 4 - 0.125 * 3 = 2.375.
    EXPECT_DOUBLE_EQ(sample(cubic, 0.5)[0], 2.375);
    // t = 2: dt = 2, s = 0.5: 0.5 * 4 + 0.125 * 2 * -1 + 0.5 * 0 - 0.125 * 2 * 5 = 0.5
    // (unscaled tangents would give 1.25).
    EXPECT_DOUBLE_EQ(sample(cubic, 2.0)[0], 0.5);
    // t = 2.5: s = 0.75: h00 = 0.15625, h10 = 0.046875, h01 = 0.84375, h11 = -0.140625:
    // 0.625 - 0.09375 + 0 - 1.40625 = -0.875.
    EXPECT_DOUBLE_EQ(sample(cubic, 2.5)[0], -0.875);
}

const double h = std::sqrt(0.5);  // sin and cos of 45 degrees.

TEST(Keyframes, SlerpAtKeysAndBetween) {
    // Identity to 90 degrees about +Z, x y z w.
    const Keyframes turn =
        keys({0, 1}, {0, 0, 0, 1, 0, 0, float(h), float(h)}, 4, Interpolation::linear, true);
    EXPECT_EQ(sample(turn, 0.0), (Values{0, 0, 0, 1}));
    const double s = std::sin(M_PI / 8), c = std::cos(M_PI / 8);
    expect_near(sample(turn, 0.5), {0, 0, s, c}, 1e-7);
    // A quarter of the way: 22.5 degrees, not the normalized lerp's angle.
    expect_near(sample(turn, 0.25), {0, 0, std::sin(M_PI / 16), std::cos(M_PI / 16)}, 1e-7);
}

TEST(Keyframes, SlerpTakesTheShortestPath) {
    const double s = std::sin(M_PI / 8), c = std::cos(M_PI / 8);
    // -q is the same 90-degree turn as q: still 45 degrees half-way, not the long way round.
    const Keyframes negated =
        keys({0, 1}, {0, 0, 0, 1, 0, 0, -float(h), -float(h)}, 4, Interpolation::linear, true);
    expect_near(sample(negated, 0.5), {0, 0, s, c}, 1e-7);
    // A 270-degree turn about +Z is -90 degrees the short way: half-way is -45.
    const Keyframes long_way =
        keys({0, 1}, {0, 0, 0, 1, 0, 0, float(h), -float(h)}, 4, Interpolation::linear, true);
    expect_near(sample(long_way, 0.5), {0, 0, -s, c}, 1e-7);
}

TEST(Keyframes, CubicSplineQuaternionsAreNormalized) {
    // Flat tangents from identity to 180 degrees about +Z: half-way the spline gives
    // (0, 0, 0.5, 0.5), which is 90 degrees once normalized.
    const Keyframes q =
        keys({0, 1}, {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}, 4,
             Interpolation::cubic_spline, true);
    expect_near(sample(q, 0.5), {0, 0, h, h});
}

TEST(Keyframes, WeightsInterpolateEachTarget) {
    const Keyframes w = keys({0, 2}, {0, 1, 1, 0.5}, 2, Interpolation::linear);
    EXPECT_EQ(sample(w, 1.0), (Values{0.5, 0.75}));
}

}  // namespace
}  // namespace glint
