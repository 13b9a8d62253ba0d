#include "app/cli_checks.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "image/image_io.h"

namespace glint {
namespace {

constexpr int max_dimension = 32768;

/// Parses "R,G,B" with finite, non-negative components.
bool parse_rgb(const std::string& s, glm::vec3& out) {
    float c[3];
    const char* p = s.data();
    const char* end = s.data() + s.size();
    for (int i = 0; i < 3; ++i) {
        auto [next, ec] = std::from_chars(p, end, c[i]);
        if (ec != std::errc() || !(c[i] >= 0.0f) || !std::isfinite(c[i])) return false;
        p = next;
        if (i < 2) {
            if (p == end || *p != ',') return false;
            ++p;
        }
    }
    if (p != end) return false;
    out = {c[0], c[1], c[2]};
    return true;
}

}  // namespace

bool parse_resolution(const std::string& s, int& w, int& h) {
    const auto x = s.find_first_of("xX");
    if (x == std::string::npos) return false;
    auto parse = [](const char* b, const char* e, int& v) {
        auto [p, ec] = std::from_chars(b, e, v);
        return ec == std::errc() && p == e && v > 0 && v <= max_dimension;
    };
    return parse(s.data(), s.data() + x, w) && parse(s.data() + x + 1, s.data() + s.size(), h);
}

bool parse_frames(const std::string& s, FrameRange& out) {
    auto parse = [](const char* b, const char* e, int& v) {
        auto [p, ec] = std::from_chars(b, e, v);
        return ec == std::errc() && p == e && b != e && v >= 0 && v <= max_frame_number;
    };
    const char* b = s.data();
    const char* e = b + s.size();
    const std::size_t dash = s.find('-');
    FrameRange r;
    if (dash == std::string::npos) {
        if (!parse(b, e, r.first)) return false;
        r.last = r.first;
    } else if (!parse(b, b + dash, r.first) || !parse(b + dash + 1, e, r.last)) {
        return false;
    }
    if (r.last < r.first || r.last - r.first >= max_sequence_frames) return false;
    out = r;
    return true;
}

bool parse_environment(const std::string& s, EnvironmentArgs& out) {
    using Kind = EnvironmentArgs::Kind;
    std::error_code ec;
    if (s == "none") {
        out.kind = Kind::none;
    } else if (s == "sky") {
        out.kind = Kind::sky;
    } else if (parse_rgb(s, out.radiance)) {
        out.kind = Kind::constant;
    } else if (s.empty() || (s.find(',') != std::string::npos && !std::filesystem::exists(s, ec))) {
        return false;
    } else {
        out.kind = Kind::map;
        out.file = s;
    }
    return true;
}

bool parse_background(const std::string& s, BackgroundArgs& out) {
    using Kind = BackgroundArgs::Kind;
    if (s == "env") {
        out.kind = Kind::env;
    } else if (s != "transparent") {
        if (!parse_rgb(s, out.color)) return false;
        out.kind = Kind::color;
    }
    return true;
}

CLI::Validator finite_in(float lo, float hi) {
    return CLI::Validator(
        [lo, hi](std::string& s) {
            float v;
            auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec == std::errc() && p == s.data() + s.size() && std::isfinite(v) && v >= lo &&
                v <= hi)
                return std::string();
            char range[64];
            std::snprintf(range, sizeof range, "from %g to %g", double(lo), double(hi));
            return "expected a finite number " + std::string(range) + ", got '" + s + "'";
        },
        "NUMBER");
}

CLI::Validator resolution_validator() {
    return CLI::Validator(
        [](std::string& s) {
            int w, h;
            return parse_resolution(s, w, h)
                       ? std::string()
                       : "expected WxH with sizes 1 to 32768, got '" + s + "'";
        },
        "WxH");
}

CLI::Validator positive_up_to(double max) {
    return CLI::Validator(
        [max](std::string& s) {
            double v = 0.0;
            auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec == std::errc() && end == s.data() + s.size() && v > 0.0 && v <= max)
                return std::string();
            char text[96];
            std::snprintf(text, sizeof text, "expected a number above 0 and at most %g, got '",
                          max);
            return text + s + "'";
        },
        "X");
}

void check_output(const std::filesystem::path& output,
                  const std::vector<std::filesystem::path>& inputs, const char* what) {
    namespace fs = std::filesystem;
    if (!can_write_image(output))
        throw CLI::ValidationError("-o", "cannot write images of type '" +
                                             output.extension().string() + "': " + output.string());
    const fs::path folder = output.parent_path();
    std::error_code ec;
    if (!folder.empty() && !fs::is_directory(folder, ec))
        throw CLI::ValidationError("-o", "folder does not exist: " + folder.string());
    for (const fs::path& input : inputs)
        if (fs::exists(output, ec) && fs::exists(input, ec) && fs::equivalent(output, input, ec))
            throw CLI::ValidationError("-o", std::string("output would overwrite the input ") +
                                                 what + ": " + output.string());
}

}  // namespace glint
