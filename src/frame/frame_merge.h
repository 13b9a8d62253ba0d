#pragma once

#include <filesystem>
#include <span>

namespace glint {

/// The frame `merge_parts` wrote.
struct MergedFrame {
    int width = 0, height = 0;
};

/// Reads EXR parts of one frame (from `glint render --region/--tile`), checks that they fit
/// together (check_parts) and writes the frame to `output`: an EXR with every channel and the
/// parts' header, or a display image tone-mapped with the exposure and curve the parts record,
/// as `glint render` would have written it. Refuses, before reading pixels, a frame that would
/// not fit in memory. Throws Error naming the offending part.
MergedFrame merge_parts(std::span<const std::filesystem::path> parts,
                        const std::filesystem::path& output);

}  // namespace glint
