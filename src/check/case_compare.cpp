#include "check/case_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.h"

namespace glint {
namespace {

const std::vector<std::string> rgb_names = {"R", "G", "B"};
const std::vector<std::string> variance_names = {"variance.R", "variance.G", "variance.B"};

/// Heat-map colour of a difference in units of its limit: black at 0, yellow at 1, red above.
glm::vec3 heat_colour(double t) {
    if (t > 1.0) return {1.0f, 0.0f, 0.0f};
    const float v = float(std::sqrt(std::max(t, 0.0)));  // sqrt: small differences show.
    return glm::vec3(0.0f, 0.0f, 0.12f) * (1.0f - v) + glm::vec3(1.0f, 0.85f, 0.0f) * v;
}

/// Noise-mode colour of a pixel's mean standardised difference z (over R, G, B): orange where
/// the new render is brighter, blue where darker, full at |z| = 2; red where significant. A
/// global shift shows as one hue dominating.
glm::vec3 signed_colour(double z, bool significant) {
    if (significant) return {1.0f, 0.0f, 0.0f};
    const float v = float(std::min(std::abs(z) / 2.0, 1.0));
    return z > 0.0 ? glm::vec3(1.0f, 0.55f, 0.0f) * v : glm::vec3(0.1f, 0.45f, 1.0f) * v;
}

ChannelImage rgb_image(const std::vector<glm::vec3>& colours, int width, int height) {
    ChannelImage heat;
    heat.width = width;
    heat.height = height;
    heat.names = rgb_names;
    heat.values.reserve(colours.size() * 3);
    for (const glm::vec3& c : colours) heat.values.insert(heat.values.end(), {c.r, c.g, c.b});
    return heat;
}

ChannelImage heat_image(const std::vector<double>& t, int width, int height) {
    std::vector<glm::vec3> colours;
    colours.reserve(t.size());
    for (double v : t) colours.push_back(heat_colour(v));
    return rgb_image(colours, width, height);
}

std::string percent(double p) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g%%", p);
    return text;
}

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

/// The variance of each pixel's difference, per channel: var_new + var_golden, or twice the
/// one present (both renders are assumed to have the same noise level).
std::vector<float> difference_variance(const ChannelImage& actual, const ChannelImage& golden) {
    const bool in_actual = actual.find(variance_names[0]) >= 0;
    const bool in_golden = golden.find(variance_names[0]) >= 0;
    if (!in_actual && !in_golden)
        throw Error(
            "noise mode needs the variance.R/G/B channels in the new render or the golden; "
            "render to .exr with a glint that writes them, or use mode \"absolute\"");
    std::vector<float> var(actual.pixels() * 3, 0.0f);
    std::size_t unknown = 0;
    for (const ChannelImage* image : {&actual, &golden}) {
        if (image->find(variance_names[0]) < 0) continue;
        const ChannelImage v =
            select_channels(*image, variance_names, image == &actual ? "new render" : "golden");
        const float scale = in_actual && in_golden ? 1.0f : 2.0f;
        for (std::size_t i = 0; i < var.size(); ++i) {
            var[i] += scale * v.values[i];
            unknown += !std::isfinite(v.values[i]);
        }
    }
    // glint writes +inf for a pixel with fewer than 2 samples: with it no difference would be
    // significant, and the case would pass whatever it shows.
    if (unknown)
        throw Error("noise mode: " + std::to_string(unknown) +
                    " variance values are infinite or NaN (pixels with fewer than 2 samples); "
                    "render with --spp 2 or more");
    return var;
}

void judge_absolute(const ChannelImage& a, const ChannelImage& b, const Thresholds& t,
                    Comparison& out) {
    out.failed = out.metrics.pixels_failed;
    out.failed_percent = 100.0 * double(out.failed) / double(a.pixels());
    const double warned_percent = 100.0 * double(out.metrics.pixels_warned) / double(a.pixels());
    std::vector<double> limit(a.pixels());
    for (std::size_t p = 0; p < a.pixels(); ++p) {
        double d = 0.0;
        for (int c = 0; c < 3; ++c) d = std::max(d, double(std::abs(a.at(p, c) - b.at(p, c))));
        limit[p] = t.fail > 0.0 ? d / t.fail : (d > 0.0 ? 2.0 : 0.0);
    }
    out.heat = heat_image(limit, a.width, a.height);
    if (out.failed_percent > t.fail_percent) {
        out.status = Status::fail;
        out.reason = percent(out.failed_percent) + " of pixels differ by more than " +
                     number(t.fail) + " (allowed " + percent(t.fail_percent) + ")";
    } else if (warned_percent > t.warn_percent || out.failed > 0) {
        out.status = Status::warn;
        out.reason =
            out.failed > 0
                ? std::to_string(out.failed) + " pixels differ by more than " + number(t.fail) +
                      ", within the allowed " + percent(t.fail_percent)
                : percent(warned_percent) + " of pixels differ by more than " + number(t.warn);
    }
}

void judge_noise(const ChannelImage& a, const ChannelImage& b, const std::vector<float>& var,
                 const Thresholds& t, Comparison& out) {
    out.noise = true;
    const std::size_t n = a.pixels();
    std::vector<glm::vec3> heat(n);
    std::array<double, 3> sum{}, sum_sq{};
    for (std::size_t p = 0; p < n; ++p) {
        bool significant = false;
        double z_sum = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double d = double(a.at(p, c)) - double(b.at(p, c));
            // |z| > k  <=>  |d| > k sigma + floor: the floor keeps zero-variance pixels (all
            // samples alike) from failing on rounding.
            const double z = d / (std::sqrt(double(var[p * 3 + c])) + t.floor / t.k);
            significant |= std::abs(z) > t.k;
            z_sum += z;
            // Clipped so a few outliers cannot dominate; the clip is symmetric, so under "same
            // image" the mean stays zero.
            const double zc = std::clamp(z, -t.k, t.k);
            sum[c] += zc;
            sum_sq[c] += zc * zc;
        }
        out.failed += significant;
        heat[p] = signed_colour(z_sum / 3.0, significant);
    }
    out.failed_percent = 100.0 * double(out.failed) / double(n);
    out.heat = rgb_image(heat, a.width, a.height);
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
        const double mean = sum[c] / double(n);
        const double sd = std::sqrt(std::max(sum_sq[c] / double(n) - mean * mean, 0.0));
        out.bias[c] = sd > 0.0 ? mean / (sd / std::sqrt(double(n)))
                               : (mean == 0.0 ? 0.0 : std::copysign(INFINITY, mean));
        if (std::abs(out.bias[c]) > std::abs(out.bias[worst])) worst = c;
    }
    char bias_text[96];
    std::snprintf(bias_text, sizeof bias_text, "channel %s is shifted by %.1f standard errors",
                  rgb_names[worst].c_str(), out.bias[worst]);
    if (out.failed_percent > t.fail_percent) {
        out.status = Status::fail;
        out.reason = percent(out.failed_percent) + " of pixels differ by more than " + number(t.k) +
                     " sigma (allowed " + percent(t.fail_percent) + ")";
    } else if (std::abs(out.bias[worst]) > t.k) {
        out.status = Status::fail;
        out.reason = bias_text;
    } else if (out.failed_percent > t.warn_percent || std::abs(out.bias[worst]) > 0.75 * t.k) {
        // 0.75 k (3 standard errors for k = 4): rare by chance, unlike k / 2 which about one
        // case in eight of three channels would reach.
        out.status = Status::warn;
        out.reason = percent(out.failed_percent) + " of pixels significant; " + bias_text;
    }
}

}  // namespace

const char* status_name(Status s) {
    switch (s) {
        case Status::pass:
            return "PASS";
        case Status::warn:
            return "WARN";
        case Status::fail:
            return "FAIL";
    }
    return "";
}

Comparison compare_case(const ChannelImage& actual, const ChannelImage& golden,
                        const Thresholds& t) {
    if (actual.width != golden.width || actual.height != golden.height)
        throw Error("new render is " + std::to_string(actual.width) + "x" +
                    std::to_string(actual.height) + " but the golden is " +
                    std::to_string(golden.width) + "x" + std::to_string(golden.height));
    const ChannelImage a = select_channels(actual, rgb_names, "new render");
    const ChannelImage b = select_channels(golden, rgb_names, "golden");
    Comparison out;
    out.status = Status::pass;
    // NaN compares false with every threshold, so it would pass silently: count it as failing.
    for (const auto& [image, what] : {std::pair{&a, "new render"}, std::pair{&b, "golden"}}) {
        const auto bad = std::count_if(image->values.begin(), image->values.end(),
                                       [](float v) { return !std::isfinite(v); });
        if (bad)
            throw Error(std::string(what) + " has " + std::to_string(bad) +
                        " infinite or NaN colour values");
    }
    CompareSettings settings;
    settings.fail_threshold = float(t.fail);
    settings.warn_threshold = float(t.warn);
    settings.fail_percent = float(t.fail_percent);
    settings.hard_fail = float(std::min(t.hard_fail, 3.4e38));
    out.metrics = compare_images(a, b, settings);
    if (t.mode == CompareMode::noise)
        judge_noise(a, b, difference_variance(actual, golden), t, out);
    else
        judge_absolute(a, b, t, out);
    if (out.metrics.max_error > t.hard_fail) {
        out.status = Status::fail;
        out.reason = "max error " + number(out.metrics.max_error) + " exceeds hardfail " +
                     number(t.hard_fail);
    }
    return out;
}

}  // namespace glint
