#include "frame/part_check.h"

#include <charconv>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "base/error.h"
#include "frame/frame_tiling.h"

namespace glint {
namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
    return out;
}

/// The order in which differences are reported: what the part is (glint's version, the scene)
/// first, then the settings by name, and last the resolved view, which follows from the rest.
int report_rank(const std::string& name) {
    if (name == "glint:version") return 0;
    if (name == "glint:scene") return 1;
    if (name == "glint:camera_to_world" || name == "glint:camera_projection") return 3;
    return 2;
}

/// The first setting, in report_rank order, whose value differs between a and b, or that one of
/// them lacks.
void check_same_settings(const PartHeader& first, const PartHeader& part) {
    const std::map<std::string, std::string> a(first.settings.begin(), first.settings.end());
    const std::map<std::string, std::string> b(part.settings.begin(), part.settings.end());
    std::set<std::pair<int, std::string>> names;
    for (const auto& [name, value] : a) names.emplace(report_rank(name), name);
    for (const auto& [name, value] : b) names.emplace(report_rank(name), name);
    auto shown = [](const std::map<std::string, std::string>& m, const std::string& name) {
        const auto it = m.find(name);
        return it == m.end() ? std::string("missing") : "'" + it->second + "'";
    };
    for (const auto& [rank, name] : names)
        if (shown(a, name) != shown(b, name))
            throw Error(part.path.string() + ": " + name + " is " + shown(b, name) + " but " +
                        first.path.string() + " has " + shown(a, name) +
                        "; parts must be rendered with the same settings");
}

const std::string* setting(const PartHeader& part, const std::string& name) {
    for (const auto& [key, value] : part.settings)
        if (key == name) return &value;
    return nullptr;
}

}  // namespace

void check_parts(std::span<const PartHeader> parts) {
    const PartHeader& first = parts.front();
    if (!setting(first, "glint:version"))
        throw Error(first.path.string() +
                    ": no glint:* settings; not written by glint render --region or --tile");
    std::vector<PixelWindow> windows;
    std::vector<std::string> names;
    for (const PartHeader& part : parts) {
        if (part.display != first.display)
            throw Error(part.path.string() + ": display window " + to_string(part.display) +
                        " differs from " + first.path.string() + "'s " + to_string(first.display));
        if (part.channels != first.channels)
            throw Error(part.path.string() + ": channels " + joined(part.channels) +
                        " differ from " + first.path.string() + "'s " + joined(first.channels));
        if (setting(part, "glint:partial"))
            throw Error(part.path.string() +
                        ": an interrupted render (--save-partial), with pixels missing");
        check_same_settings(first, part);
        windows.push_back(part.data);
        names.push_back(part.path.string());
    }
    if (const auto problem = tiling_problem(first.display, windows, names))
        throw Error("parts do not tile the frame " + to_string(first.display) + ": " + *problem);
}

DisplaySettings recorded_display(const PartHeader& part) {
    DisplaySettings display;
    const std::string* exposure = setting(part, "glint:exposure");
    const std::string* curve = setting(part, "glint:tonemap");
    bool exposure_ok = false;
    if (exposure) {
        const char* end = exposure->data() + exposure->size();
        const auto [ptr, ec] = std::from_chars(exposure->data(), end, display.exposure_ev);
        exposure_ok = ec == std::errc() && ptr == end;
    }
    if (!exposure_ok || !curve || !parse_tonemap(*curve, display.tonemap))
        throw Error(part.path.string() +
                    ": no valid glint:exposure and glint:tonemap to tone-map it with");
    const std::string* transparent = setting(part, "glint:transparent");
    display.alpha = transparent && *transparent == "true";
    return display;
}

}  // namespace glint
