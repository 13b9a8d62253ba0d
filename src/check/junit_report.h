#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "check/case_report.h"

namespace glint {

/// Writes a JUnit XML file: one <testcase> per case; a failed comparison is a <failure> and a
/// failed render an <error>, each with the reason and metrics. Throws Error.
void write_junit_report(const std::filesystem::path& path, const std::vector<CaseReport>& reports,
                        const std::string& suite);

/// `text` with &, <, >, " and ' escaped for XML and HTML.
std::string xml_escape(const std::string& text);

}  // namespace glint
