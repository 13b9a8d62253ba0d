#include "check/case_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {

std::string metrics_text(const CaseReport& r) {
    if (!r.compared) return "";
    const CompareResult& m = r.comparison.metrics;
    char psnr[32] = "inf";  // Identical images have no error to take the logarithm of.
    if (std::isfinite(m.psnr)) std::snprintf(psnr, sizeof psnr, "%.1f", m.psnr);
    char text[256];
    std::snprintf(text, sizeof text, "mean=%.3g rms=%.3g max=%.3g at %d,%d psnr=%s failed=%zu/%zu",
                  m.mean_error, m.rms_error, m.max_error, m.max_x, m.max_y, psnr,
                  r.comparison.failed, m.pixels);
    std::string out = text;
    if (r.comparison.noise) {
        std::snprintf(text, sizeof text, " bias=%.2f,%.2f,%.2f", r.comparison.bias[0],
                      r.comparison.bias[1], r.comparison.bias[2]);
        out += text;
    }
    return out;
}

std::string summary_line(const CaseReport& r) {
    std::string line = std::string(status_name(r.status)) + " " + r.name;
    if (r.compared) line += "  " + metrics_text(r);
    if (!r.reason.empty()) line += "  (" + r.reason + ")";
    return line;
}

std::vector<const CaseReport*> failures_first(const std::vector<CaseReport>& reports) {
    std::vector<const CaseReport*> out;
    for (const CaseReport& r : reports) out.push_back(&r);
    std::stable_sort(out.begin(), out.end(), [](const CaseReport* a, const CaseReport* b) {
        if (a->status != b->status) return int(a->status) > int(b->status);
        return a->name < b->name;
    });
    return out;
}

}  // namespace glint
