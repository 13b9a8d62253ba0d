// The comparison behind glint check, on synthetic images: EXRs written here with OpenImageIO,
// Gaussian noise of known variance and that variance in variance.R/G/B channels.

#include "check/case_compare.h"

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "base/error.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

constexpr int width = 64, height = 48;

/// The noiseless image: smooth gradients, different per channel.
float mean_at(int x, int y, int c) {
    return 0.15f + 0.6f * float(x) / width + 0.2f * float(y) / height + 0.05f * float(c);
}

/// Standard deviation of the pixel mean: larger in brighter pixels, as in a render.
float sigma_at(float mean) {
    return 0.02f + 0.05f * mean;
}

struct Variant {
    unsigned seed = 1;
    float scale = 1.0f;    ///< Multiplies the mean (a dimmer light).
    bool patch = false;    ///< A 10x10 "texture" patch changed.
    bool variance = true;  ///< Write the variance channels.
    bool noise = true;
};

/// Writes one noise realisation of the image as an EXR and reads it back as check does.
ChannelImage noisy_exr(const Variant& v, const std::string& name) {
    const int n = v.variance ? 7 : 4;
    OIIO::ImageSpec spec(width, height, n, OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"R", "G", "B", "A"};
    if (v.variance)
        spec.channelnames.insert(spec.channelnames.end(),
                                 {"variance.R", "variance.G", "variance.B"});
    OIIO::ImageBuf buf(spec);
    std::mt19937 rng(v.seed);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    std::vector<float> px(n);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 3; ++c) {
                float m = mean_at(x, y, c) * v.scale;
                if (v.patch && x >= 20 && x < 30 && y >= 10 && y < 20) m = c == 1 ? 0.9f : 0.1f;
                const float s = sigma_at(m);
                px[c] = m + (v.noise ? s * gauss(rng) : 0.0f);
                if (v.variance) px[4 + c] = s * s;
            }
            px[3] = 1.0f;
            buf.setpixel(x, y, px.data());
        }
    // One folder per test: CTest runs the tests of this file in parallel processes, and they
    // write images of the same names.
    const fs::path dir = test_scratch_dir("check_compare");
    const fs::path path = dir / (name + ".exr");
    EXPECT_TRUE(buf.write(path.string())) << buf.geterror();
    return read_channels(path);
}

Thresholds noise_mode() {
    Thresholds t;
    t.mode = CompareMode::noise;
    t.fail_percent = 1.0;
    t.warn_percent = 0.5;
    return t;
}

TEST(NoiseCompare, TwoRealisationsOfTheSameImagePass) {
    const ChannelImage golden = noisy_exr({.seed = 1}, "golden");
    const ChannelImage actual = noisy_exr({.seed = 2}, "same");
    const Comparison c = compare_case(actual, golden, noise_mode());
    EXPECT_EQ(c.status, Status::pass) << c.reason;
    EXPECT_LT(c.failed_percent, 0.2);
    for (double b : c.bias) EXPECT_LT(std::abs(b), 3.0);
    EXPECT_GT(c.metrics.max_error, 0.05);  // The images really are noisy.
    std::size_t blue = 0;                  // Heat map: about as much darker as brighter.
    for (std::size_t p = 0; p < c.heat.pixels(); ++p) blue += c.heat.at(p, 2) > c.heat.at(p, 0);
    EXPECT_NEAR(double(blue) / double(c.heat.pixels()), 0.5, 0.05);
}

TEST(NoiseCompare, AbsoluteModeFailsOnTheSameNoisyImages) {
    const ChannelImage golden = noisy_exr({.seed = 1}, "golden");
    const ChannelImage actual = noisy_exr({.seed = 2}, "same");
    const Comparison c = compare_case(actual, golden, Thresholds{});
    EXPECT_EQ(c.status, Status::fail);
    EXPECT_GT(c.failed_percent, 50.0);
}

TEST(NoiseCompare, ThreePercentDimmerFailsOnTheShiftedMean) {
    const ChannelImage golden = noisy_exr({.seed = 1}, "golden");
    const ChannelImage actual = noisy_exr({.seed = 2, .scale = 0.97f}, "dimmer");
    const Comparison c = compare_case(actual, golden, noise_mode());
    EXPECT_EQ(c.status, Status::fail);
    // Few single pixels are significant: the global test catches it.
    EXPECT_LT(c.failed_percent, 1.0);
    for (double b : c.bias) EXPECT_LT(b, -4.0);
    EXPECT_NE(c.reason.find("shifted"), std::string::npos) << c.reason;
    // The heat map leans blue (darker) where equal noise would be half orange, half blue.
    std::size_t blue = 0;
    for (std::size_t p = 0; p < c.heat.pixels(); ++p) blue += c.heat.at(p, 2) > c.heat.at(p, 0);
    EXPECT_GT(double(blue) / double(c.heat.pixels()), 0.6);
}

TEST(NoiseCompare, ChangedPatchFailsAndShowsInTheHeatMap) {
    const ChannelImage golden = noisy_exr({.seed = 1}, "golden");
    const ChannelImage actual = noisy_exr({.seed = 2, .patch = true}, "patch");
    const Comparison c = compare_case(actual, golden, noise_mode());
    EXPECT_EQ(c.status, Status::fail);
    EXPECT_GE(c.failed, 95u);   // The 100 patch pixels (minus chance).
    EXPECT_LE(c.failed, 110u);  // ... and hardly any others.
    const std::size_t inside = std::size_t(15) * width + 25, outside = std::size_t(40) * width + 50;
    EXPECT_EQ(c.heat.at(inside, 0), 1.0f);  // Red: over the limit.
    EXPECT_EQ(c.heat.at(inside, 1), 0.0f);
    EXPECT_FALSE(c.heat.at(outside, 0) == 1.0f && c.heat.at(outside, 1) == 0.0f);
}

TEST(NoiseCompare, VarianceFromOneImageIsDoubled) {
    const ChannelImage golden = noisy_exr({.seed = 1}, "golden");
    const ChannelImage actual = noisy_exr({.seed = 2, .variance = false}, "no_variance");
    EXPECT_EQ(compare_case(actual, golden, noise_mode()).status, Status::pass);
    EXPECT_EQ(compare_case(golden, actual, noise_mode()).status, Status::pass);
    // Doubling matters: with only the one variance (not doubled) about 5% of pixels would be
    // beyond 4 sigma / sqrt(2); check that the test stays calibrated.
    EXPECT_LT(compare_case(actual, golden, noise_mode()).failed_percent, 0.2);
}

TEST(NoiseCompare, NoVarianceAnywhereIsAClearError) {
    const ChannelImage a = noisy_exr({.seed = 1, .variance = false}, "plain_a");
    const ChannelImage b = noisy_exr({.seed = 2, .variance = false}, "plain_b");
    try {
        compare_case(a, b, noise_mode());
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("variance"), std::string::npos) << e.what();
    }
}

TEST(AbsoluteCompare, FollowsIdiffSemantics) {
    const ChannelImage golden = noisy_exr({.noise = false}, "clean");
    ChannelImage actual = golden;
    EXPECT_EQ(compare_case(actual, golden, Thresholds{}).status, Status::pass);

    actual.values[(std::size_t(5) * width + 7) * actual.channels() + 1] += 0.05f;  // One pixel.
    Thresholds t;  // fail 0.02, failpercent 0.1: one pixel of 3072 is 0.03%.
    Comparison c = compare_case(actual, golden, t);
    EXPECT_EQ(c.status, Status::warn) << c.reason;  // idiff: some pixels failed, within limit.
    EXPECT_EQ(c.failed, 1u);
    EXPECT_EQ(c.metrics.max_x, 7);
    EXPECT_EQ(c.metrics.max_y, 5);
    EXPECT_NEAR(c.metrics.max_error, 0.05, 1e-6);
    // RMS over the 3 colour channels of all pixels; PSNR with peak 1.
    EXPECT_NEAR(c.metrics.rms_error, std::sqrt(0.05 * 0.05 / (3.0 * width * height)), 1e-6);
    EXPECT_NEAR(c.metrics.psnr, 20.0 * std::log10(1.0 / c.metrics.rms_error), 1e-9);

    t.fail_percent = 0.01;
    EXPECT_EQ(compare_case(actual, golden, t).status, Status::fail);
    t.fail_percent = 0.1;
    t.hard_fail = 0.04;
    EXPECT_EQ(compare_case(actual, golden, t).status, Status::fail);
    t.hard_fail = 1.0;
    t.fail = 0.06;
    t.warn = 0.06;
    EXPECT_EQ(compare_case(actual, golden, t).status, Status::pass);
}

TEST(NoiseCompare, InfiniteVarianceIsAnErrorNotAPass) {
    const ChannelImage golden = noisy_exr({.seed = 1}, "golden");
    ChannelImage actual = noisy_exr({.seed = 2, .patch = true}, "patch");
    const int v = actual.find("variance.G");
    actual.values[std::size_t(3) * actual.channels() + v] = INFINITY;  // A 1-sample pixel.
    try {
        compare_case(actual, golden, noise_mode());
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("1 variance values are infinite"), std::string::npos)
            << e.what();
    }
}

TEST(AbsoluteCompare, NanInTheRenderFails) {
    const ChannelImage golden = noisy_exr({.noise = false}, "clean");
    ChannelImage actual = golden;
    actual.values[2] = NAN;
    EXPECT_THROW(compare_case(actual, golden, Thresholds{}), Error);
    EXPECT_THROW(compare_case(golden, actual, noise_mode()), Error);
}

TEST(AbsoluteCompare, DifferentSizesAreAnError) {
    const ChannelImage golden = noisy_exr({.noise = false}, "clean");
    ChannelImage small = golden;
    small.width = 32;
    small.values.resize(small.pixels() * small.channels());
    EXPECT_THROW(compare_case(small, golden, Thresholds{}), Error);
}

}  // namespace
}  // namespace glint
