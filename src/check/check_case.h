#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace glint {

/// How a new render is judged against its golden image.
enum class CompareMode {
    absolute,  ///< idiff: a pixel fails when a channel differs by more than `fail`.
    noise,     ///< A pixel fails when the difference is significant given both images' variance.
};

/// A case's pass/warn/fail rules (manifest key in brackets).
struct Thresholds {
    CompareMode mode = CompareMode::absolute;                    ///< [mode]
    double fail = 0.02;                                          ///< [fail] per-pixel, absolute.
    double warn = 0.01;                                          ///< [warn] per-pixel, absolute.
    double fail_percent = 0.1;                                   ///< [failpercent] of all pixels.
    double warn_percent = 0.1;                                   ///< [warnpercent] of all pixels.
    double hard_fail = std::numeric_limits<double>::infinity();  ///< [hardfail] any channel.
    double k = 4.0;                 ///< [k] noise mode: significance in standard deviations.
    double floor = 1e-3;            ///< [floor] noise mode: absolute slack added to k * sigma.
    bool fail_percent_set = false;  ///< The manifest gave failpercent (noise mode default: 1).
    bool warn_percent_set = false;  ///< The manifest gave warnpercent (noise: failpercent / 2).
};

/// One golden-image test: render `scene` with `flags`, compare with `golden`.
struct CheckCase {
    std::string name;
    std::filesystem::path scene;
    std::filesystem::path golden;
    std::vector<std::string> flags;  ///< `glint render` arguments, e.g. {"--spp", "16"}.
    Thresholds thresholds;
};

}  // namespace glint
