#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "app/cli.h"

// What several commands' options check and parse: sizes, colours, numbers in a range, outputs.

namespace glint {

/// Parses "WxH" into positive sizes no larger than 32768.
bool parse_resolution(const std::string& s, int& w, int& h);

/// The most frames one --frames range renders, and the largest frame number.
constexpr int max_sequence_frames = 100000;
constexpr int max_frame_number = 10000000;

/// Parses --frames: "F0-F1" (F0 <= F1) or "F", frame numbers from 0 to max_frame_number, at most
/// max_sequence_frames of them.
bool parse_frames(const std::string& s, FrameRange& out);

/// Parses --env: "none", "sky", "R,G,B" or an image file. A value with a comma that is neither a
/// colour nor an existing file is taken for a mistyped colour (a usage error), so that
/// "-1,0,0" or "1,1" is refused here rather than reported as a missing file.
bool parse_environment(const std::string& s, EnvironmentArgs& out);

/// Parses --background: "env", "transparent" (which leaves `out` automatic) or "R,G,B".
bool parse_background(const std::string& s, BackgroundArgs& out);

/// Accepts a finite number in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finite_in(float lo, float hi);

/// Accepts a number in (0, max].
CLI::Validator positive_up_to(double max);

/// Accepts "WxH" as parse_resolution does.
CLI::Validator resolution_validator();

/// A CLI11 check by one of glint's parsers (true when the text parses).
template <class Parse>
CLI::Validator parser_validator(Parse parse, const std::string& syntax) {
    return CLI::Validator(
        [parse, syntax](std::string& s) {
            return parse(s) ? std::string() : "expected " + syntax + ", got '" + s + "'";
        },
        syntax);
}

/// Usage checks of an output image that need the file system: a writable type, an existing
/// folder, not one of the inputs. Throws CLI::ValidationError.
void check_output(const std::filesystem::path& output,
                  const std::vector<std::filesystem::path>& inputs, const char* what);

}  // namespace glint
