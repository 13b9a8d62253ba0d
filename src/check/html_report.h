#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/case_report.h"

namespace glint {

/// Writes one self-contained HTML page at `path`: a summary header, then per case (failures
/// first) a PASS/WARN/FAIL badge, the metrics and golden | new | diff side by side. The images
/// are PNG copies in `<stem>_images/` beside the page (EXRs tone-mapped by glint's PNG writer),
/// linked relatively, so the folder can be moved or archived as a whole. Returns every file
/// written. Throws Error.
std::vector<std::filesystem::path> write_html_report(const std::filesystem::path& path,
                                                     const std::vector<CaseReport>& reports,
                                                     const std::string& title);

}  // namespace glint
