#include "render/pixel_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/sampler.h"

namespace glint {
namespace {

/// ∫ g(x) dx over [a, b] by the midpoint rule, straight from the filter's formula.
template <class G>
double integrate(G g, double a, double b, int steps = 200000) {
    double sum = 0.0;
    const double h = (b - a) / steps;
    for (int i = 0; i < steps; ++i) sum += g(a + (i + 0.5) * h);
    return sum * h;
}

/// Film offsets from the centre along x for n stratified u, and their weights.
void sample_axis(const PixelFilter& f, int n, std::vector<double>& x, std::vector<float>& w) {
    for (int i = 0; i < n; ++i) {
        const FilterSample s = f.sample({(i + 0.5f) / float(n), 0.5f});
        x.push_back(double(s.offset.x) - 0.5);
        w.push_back(s.weight);
    }
}

TEST(PixelFilter, BoxIsTheUnitSquareBitForBit) {
    const PixelFilter box;
    for (uint32_t i = 0; i < 1000; ++i) {
        const glm::vec2 u = Sampler(1, 3, 4, i).pixel_2d();
        const FilterSample s = box.sample(u);
        ASSERT_EQ(s.offset, u);
        ASSERT_EQ(s.weight, 1.0f);
    }
}

TEST(PixelFilter, TheMiddleOfTheSquareMapsToThePixelCentre) {
    for (FilterKind k : {FilterKind::box, FilterKind::gaussian, FilterKind::mitchell}) {
        const FilterSample s = PixelFilter(k).sample(glm::vec2(0.5f));
        EXPECT_EQ(s.offset, glm::vec2(0.5f));
        EXPECT_EQ(s.weight, 1.0f);
    }
}

TEST(PixelFilter, ParsesNames) {
    FilterKind k;
    EXPECT_TRUE(parse_filter("mitchell", k));
    EXPECT_EQ(k, FilterKind::mitchell);
    EXPECT_TRUE(parse_filter("gaussian", k));
    EXPECT_EQ(k, FilterKind::gaussian);
    EXPECT_TRUE(parse_filter("box", k));
    EXPECT_EQ(k, FilterKind::box);
    EXPECT_FALSE(parse_filter("lanczos", k));
}

struct FilterCase {
    FilterKind kind;
    float radius;  // 0: the default.
    const char* name;
};

class FilterDistribution : public testing::TestWithParam<FilterCase> {};

TEST_P(FilterDistribution, OffsetsFollowTheAbsoluteFilter) {
    const PixelFilter f(GetParam().kind, GetParam().radius);
    const double r = f.radius();
    auto abs_f = [&](double x) { return std::abs(double(f.eval(float(x)))); };
    const double mass = integrate(abs_f, -r, r);
    std::vector<double> x;
    std::vector<float> w;
    const int n = 200000;
    sample_axis(f, n, x, w);

    // Moments: mean 0 (symmetric), second moment that of |f| normalised.
    double m1 = 0, m2 = 0;
    for (double v : x) {
        ASSERT_LE(std::abs(v), r + 1e-6);
        m1 += v / n;
        m2 += v * v / n;
    }
    const double expected_m2 = integrate([&](double t) { return t * t * abs_f(t); }, -r, r) / mass;
    EXPECT_NEAR(m1, 0.0, 1e-4);
    EXPECT_NEAR(m2, expected_m2, 2e-3 * expected_m2);

    // Histogram against the mass of |f| in each bin.
    constexpr int bins = 24;
    std::vector<double> count(bins, 0.0);
    for (double v : x) count[std::min(bins - 1, int((v + r) / (2 * r) * bins))] += 1.0 / n;
    for (int b = 0; b < bins; ++b) {
        const double lo = -r + 2 * r * b / bins, hi = lo + 2 * r / bins;
        EXPECT_NEAR(count[b], integrate(abs_f, lo, hi, 20000) / mass, 1e-3) << "bin " << b;
    }

    // Weights carry the sign of f: the negative fraction is the negative lobes' share of |f|.
    double negative = 0;
    for (float v : w) negative += v < 0.0f ? 1.0 / n : 0.0;
    const double expected_negative =
        integrate([&](double t) { return f.eval(float(t)) < 0.0f ? abs_f(t) : 0.0; }, -r, r) / mass;
    EXPECT_NEAR(negative, expected_negative, 1e-3);
    if (GetParam().kind == FilterKind::mitchell)
        EXPECT_GT(negative, 0.01);
    else
        EXPECT_EQ(negative, 0.0);
}

std::string case_name(const testing::TestParamInfo<FilterCase>& info) {
    return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Kinds, FilterDistribution,
                         testing::Values(FilterCase{FilterKind::gaussian, 0.0f, "gaussian"},
                                         FilterCase{FilterKind::mitchell, 0.0f, "mitchell"},
                                         FilterCase{FilterKind::gaussian, 3.0f, "gaussian_r3"},
                                         FilterCase{FilterKind::mitchell, 1.0f, "mitchell_r1"},
                                         FilterCase{FilterKind::box, 1.0f, "box_r1"}),
                         case_name);

TEST(PixelFilter, TwoDimensionalSignsMultiply) {
    // Through the points the renderer uses: the 2D weight is negative when exactly one axis
    // falls in a negative lobe, with probability 2 p (1 - p).
    const PixelFilter f(FilterKind::mitchell);
    std::vector<double> x;
    std::vector<float> w;
    const int n = 100000;
    sample_axis(f, n, x, w);
    double p = 0;
    for (float v : w) p += v < 0.0f ? 1.0 / n : 0.0;
    double negative = 0;
    for (uint32_t i = 0; i < uint32_t(n); ++i)
        negative += f.sample(Sampler(1, 0, 0, i).pixel_2d()).weight < 0.0f ? 1.0 / n : 0.0;
    EXPECT_NEAR(negative, 2 * p * (1 - p), 2e-3);
}

TEST(PixelFilter, ShapesAndRadii) {
    const PixelFilter g(FilterKind::gaussian), m(FilterKind::mitchell);
    EXPECT_EQ(g.radius(), 1.5f);
    EXPECT_EQ(m.radius(), 2.0f);
    EXPECT_EQ(g.eval(1.5f), 0.0f);  // Shifted to reach zero at the radius.
    EXPECT_GT(g.eval(0.0f), g.eval(0.5f));
    // Mitchell B = C = 1/3: f(0) = (6 - 2B) / 6 = 8/9, f(1) = 1/18, f(2) = 0, negative between.
    EXPECT_NEAR(m.eval(0.0f), 8.0f / 9.0f, 1e-6f);
    EXPECT_NEAR(m.eval(1.0f), 1.0f / 18.0f, 1e-6f);
    EXPECT_EQ(m.eval(2.0f), 0.0f);
    EXPECT_LT(m.eval(1.5f), 0.0f);
    // Other radii stretch the same shapes: sigma = radius / 3, Mitchell's zero at radius / 2...
    const PixelFilter g3(FilterKind::gaussian, 3.0f), m4(FilterKind::mitchell, 4.0f);
    EXPECT_NEAR(g3.eval(1.0f) / g3.eval(0.0f),
                (std::exp(-0.5 * 1.0 / 1.0) - std::exp(-4.5)) / (1.0 - std::exp(-4.5)), 1e-5);
    EXPECT_NEAR(m4.eval(2.0f), 1.0f / 18.0f, 1e-6f);
    EXPECT_EQ(default_filter_radius(FilterKind::box), 0.5f);
    // ... and a wider box spreads the points uniformly over [-r, r] about the centre.
    const FilterSample wide = PixelFilter(FilterKind::box, 1.0f).sample({0.0f, 0.75f});
    EXPECT_EQ(wide.offset, glm::vec2(-0.5f, 1.0f));
}

}  // namespace
}  // namespace glint
