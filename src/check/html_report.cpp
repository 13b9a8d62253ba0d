#include "check/html_report.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "check/junit_report.h"
#include "image/channel_image.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

/// A PNG a browser can show for `source`: a copy of a PNG, or an EXR's colour tone-mapped the
/// way `glint render -o X.png` would. Returns false when the source is missing or unreadable.
bool write_preview(const fs::path& source, const fs::path& target) {
    std::error_code ec;
    if (source.empty() || !fs::is_regular_file(source, ec)) return false;
    if (source.extension() == ".png")
        return fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
    try {
        write_display_image(select_channels(read_channels(source), {"R", "G", "B"}, source), target,
                            {});
        return true;
    } catch (const Error&) {
        return false;
    }
}

const char* style = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 24px; background: #f4f4f6; color: #222; }
h1 { font-size: 20px; margin: 0 0 4px; }
.summary { margin-bottom: 20px; color: #444; }
.case { background: #fff; border-radius: 6px; padding: 12px 16px; margin-bottom: 16px;
        box-shadow: 0 1px 3px rgba(0,0,0,.15); }
.badge { display: inline-block; padding: 2px 8px; border-radius: 4px; color: #fff;
         font-weight: bold; margin-right: 8px; }
.PASS { background: #2e7d32; } .WARN { background: #ef8f00; } .FAIL { background: #c62828; }
.reason { color: #a00; margin: 6px 0; }
.images { display: flex; gap: 12px; flex-wrap: wrap; margin-top: 8px; }
figure { margin: 0; } figcaption { color: #555; font-size: 12px; }
img { min-width: 192px; image-rendering: pixelated; border: 1px solid #ccc; }
.missing { width: 192px; height: 108px; display: flex; align-items: center;
           justify-content: center; background: #eee; color: #888; border: 1px dashed #bbb; }
table { border-collapse: collapse; margin-top: 6px; }
td { padding: 1px 10px 1px 0; font-family: monospace; }
)";

void figure(std::ostream& out, const std::string& caption, const fs::path& relative, bool ok) {
    out << "<figure>";
    if (ok)
        out << "<img src=\"" << xml_escape(relative.generic_string()) << "\" alt=\""
            << xml_escape(caption) << "\">";
    else
        out << "<div class=\"missing\">"
            << (caption.starts_with("diff") ? "no diff (not needed)" : "no image") << "</div>";
    out << "<figcaption>" << xml_escape(caption) << "</figcaption></figure>";
}

void metrics_table(std::ostream& out, const CaseReport& r) {
    if (!r.compared) return;
    const CompareResult& m = r.comparison.metrics;
    out << "<table>";
    auto row = [&](const char* key, const std::string& value) {
        out << "<tr><td>" << key << "</td><td>" << xml_escape(value) << "</td></tr>";
    };
    row("mean error", std::to_string(m.mean_error));
    row("RMS error", std::to_string(m.rms_error));
    row("max error", std::to_string(m.max_error) + " at " + std::to_string(m.max_x) + "," +
                         std::to_string(m.max_y));
    row("PSNR", std::isfinite(m.psnr) ? std::to_string(m.psnr) + " dB" : "inf (identical)");
    row(r.comparison.noise ? "significant pixels" : "failing pixels",
        std::to_string(r.comparison.failed) + " of " + std::to_string(m.pixels) + " (" +
            std::to_string(r.comparison.failed_percent) + "%)");
    if (r.comparison.noise) {
        std::ostringstream bias;
        bias << r.comparison.bias[0] << ", " << r.comparison.bias[1] << ", "
             << r.comparison.bias[2];
        row("bias R, G, B (std. errors)", bias.str());
    }
    out << "</table>";
}

}  // namespace

std::vector<fs::path> write_html_report(const fs::path& path,
                                        const std::vector<CaseReport>& reports,
                                        const std::string& title) {
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    const fs::path images_rel = path.stem().string() + "_images";
    std::error_code ec;
    fs::create_directories(dir / images_rel, ec);
    if (ec) throw Error((dir / images_rel).string() + ": cannot create folder: " + ec.message());

    int counts[3] = {0, 0, 0};
    for (const CaseReport& r : reports) ++counts[int(r.status)];
    std::vector<fs::path> written;
    std::ostringstream body;
    for (const CaseReport* r : failures_first(reports)) {
        body << "<div class=\"case\" id=\"" << xml_escape(r->name) << "\"><span class=\"badge "
             << status_name(r->status) << "\">" << status_name(r->status) << "</span><b>"
             << xml_escape(r->name) << "</b> <small>" << xml_escape(r->scene.string())
             << "</small>";
        if (!r->reason.empty())
            body << "<div class=\"reason\">" << xml_escape(r->reason) << "</div>";
        metrics_table(body, *r);
        body << "<div class=\"images\">";
        const struct {
            const char* caption;
            const char* suffix;
            fs::path source;
        } panels[] = {
            {"golden", ".golden.png", r->golden},
            {"new", ".new.png", r->rendered ? r->actual : fs::path()},
            {r->comparison.noise ? "diff (orange: brighter, blue: darker, by z; red: significant)"
                                 : "diff (black: equal, yellow: at the limit, red: over)",
             ".diff.png", r->diff}};
        for (const auto& p : panels) {
            const fs::path rel = images_rel / (r->name + p.suffix);
            const bool ok = write_preview(p.source, dir / rel);
            if (ok) written.push_back(dir / rel);
            figure(body, p.caption, rel, ok);
        }
        body << "</div></div>\n";
    }

    std::ofstream out(path);
    if (!out) throw Error(path.string() + ": cannot write HTML report");
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
        << xml_escape(title) << "</title><style>" << style << "</style></head><body>\n"
        << "<h1>" << xml_escape(title) << "</h1>\n<div class=\"summary\">" << reports.size()
        << " cases: <span class=\"badge FAIL\">" << counts[int(Status::fail)]
        << " failed</span><span class=\"badge WARN\">" << counts[int(Status::warn)]
        << " warned</span><span class=\"badge PASS\">" << counts[int(Status::pass)]
        << " passed</span></div>\n"
        << body.str() << "</body></html>\n";
    out.close();
    if (!out) throw Error(path.string() + ": cannot write HTML report");
    written.push_back(path);
    return written;
}

}  // namespace glint
