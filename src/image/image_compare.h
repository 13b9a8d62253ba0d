#pragma once

#include <cstddef>

namespace glint {

struct ChannelImage;

/// Thresholds in the manner of OpenImageIO's idiff: a pixel fails when any channel differs by
/// more than fail_threshold; the comparison fails when more than fail_percent of pixels fail or
/// any channel differs by more than hard_fail.
struct CompareSettings {
    float fail_threshold = 0.02f;
    float warn_threshold = 0.01f;
    float fail_percent = 0.5f;
    float hard_fail = 1.0f;
};

/// The outcome of comparing two images.
struct CompareResult {
    bool passed = false;
    double mean_error = 0.0;
    double rms_error = 0.0;
    double psnr = 0.0;
    double max_error = 0.0;
    int max_x = 0, max_y = 0;
    std::size_t pixels_failed = 0;
    std::size_t pixels_warned = 0;
    std::size_t pixels = 0;
};

/// Compares `actual` against `expected` over all their channels (same size and channel count;
/// throws Error otherwise).
CompareResult compare_images(const ChannelImage& actual, const ChannelImage& expected,
                             const CompareSettings& settings);

}  // namespace glint
