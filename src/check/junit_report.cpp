#include "check/junit_report.h"

#include <fstream>

#include "base/error.h"

namespace glint {

std::string xml_escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

void write_junit_report(const std::filesystem::path& path, const std::vector<CaseReport>& reports,
                        const std::string& suite) {
    int failures = 0, errors = 0;
    double seconds = 0.0;
    for (const CaseReport& r : reports) {
        if (r.status == Status::fail) (r.rendered ? failures : errors) += 1;
        seconds += r.seconds;
    }
    std::ofstream out(path);
    if (!out) throw Error(path.string() + ": cannot write JUnit report");
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<testsuites>\n  <testsuite name=\"" << xml_escape(suite) << "\" tests=\""
        << reports.size() << "\" failures=\"" << failures << "\" errors=\"" << errors
        << "\" time=\"" << seconds << "\">\n";
    for (const CaseReport& r : reports) {
        out << "    <testcase classname=\"glint.check\" name=\"" << xml_escape(r.name)
            << "\" time=\"" << r.seconds << "\"";
        const std::string detail = xml_escape(metrics_text(r));
        if (r.status == Status::fail) {
            const char* tag = r.rendered ? "failure" : "error";
            out << ">\n      <" << tag << " message=\"" << xml_escape(r.reason) << "\">" << detail
                << "</" << tag << ">\n    </testcase>\n";
        } else {
            out << ">\n      <system-out>" << status_name(r.status) << " " << detail
                << (r.reason.empty() ? "" : " (" + xml_escape(r.reason) + ")")
                << "</system-out>\n    </testcase>\n";
        }
    }
    out << "  </testsuite>\n</testsuites>\n";
    out.close();
    if (!out) throw Error(path.string() + ": cannot write JUnit report");
}

}  // namespace glint
