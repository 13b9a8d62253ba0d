#pragma once

#include <array>
#include <string>

#include "check/check_case.h"
#include "image/channel_image.h"
#include "image/image_compare.h"

namespace glint {

enum class Status { pass, warn, fail };

/// "PASS", "WARN" or "FAIL".
const char* status_name(Status s);

/// How a new render compares with its golden.
struct Comparison {
    Status status = Status::fail;
    std::string reason;      ///< Why it warned or failed; empty on a pass.
    CompareResult metrics;   ///< Mean, RMS, max error and PSNR over R, G, B (both modes).
    std::size_t failed = 0;  ///< Failing pixels: over `fail` (absolute) or significant (noise).
    double failed_percent = 0.0;
    bool noise = false;
    /// Noise mode: per channel, the mean standardised difference in units of its standard error
    /// (a t statistic); a global brightness change shows here before single pixels fail.
    std::array<double, 3> bias{};
    /// Linear RGB heat map. Absolute mode: black = equal, yellow = at the limit, red = over.
    /// Noise mode: orange = brighter, blue = darker (by the mean z, full at 2), red = significant.
    ChannelImage heat;
};

/// Compares the R, G, B channels of `actual` with `golden` under `t`. Noise mode takes the
/// variance of each pixel mean from the `variance.R/G/B` channels of either image (one present:
/// doubled; neither: Error). Throws Error on different sizes or missing channels.
Comparison compare_case(const ChannelImage& actual, const ChannelImage& golden,
                        const Thresholds& t);

}  // namespace glint
