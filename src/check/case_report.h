#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/case_compare.h"

namespace glint {

/// Everything known about one case after it ran: what the reports show.
struct CaseReport {
    std::string name;
    std::filesystem::path scene;
    Status status = Status::fail;
    std::string reason;     ///< Why it failed or warned (render error, comparison, size).
    bool rendered = false;  ///< The render exited 0 and wrote its image.
    bool compared = false;  ///< `comparison` holds metrics.
    Comparison comparison;  ///< Its heat map is not kept (written to `diff` instead).
    std::filesystem::path actual, golden, diff;  ///< diff is empty when none was written.
    std::filesystem::path log;                   ///< The render's output.
    double seconds = 0.0;                        ///< Render wall time.
};

/// The per-case stdout line: "PASS name  mean=... max=... psnr=..." plus the reason, if any.
std::string summary_line(const CaseReport& r);

/// The metrics as one line, for reports ("mean=... rms=... max=... at x,y psnr=...").
std::string metrics_text(const CaseReport& r);

/// Cases ordered for reading: failures first, then warnings, then passes; by name within each.
std::vector<const CaseReport*> failures_first(const std::vector<CaseReport>& reports);

}  // namespace glint
