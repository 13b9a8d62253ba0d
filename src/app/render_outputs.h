#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace glint {

/// The file of frame `frame` (0-based) of `count`: the last run of '#' in the file name replaced
/// by the frame number, zero-padded to the run's length (more digits when needed). A name
/// without a run gets "_" and as many '#' as count - 1 has digits (at least 3) before its
/// extension: spin.png becomes spin_000.png, spin_001.png, ...
std::filesystem::path frame_file(const std::filesystem::path& pattern, int frame, int count);

/// A batch's output for `scene`: folder/STEM.FORMAT (STEM the scene's file name without its
/// extension).
std::filesystem::path batch_file(const std::filesystem::path& folder,
                                 const std::filesystem::path& scene, const std::string& format);

/// Why a batch cannot write its outputs: two scenes of the same file name (which would write
/// the same output), or a folder that does not exist. Empty when it can.
std::string batch_problem(const std::filesystem::path& folder,
                          std::span<const std::filesystem::path> scenes);

}  // namespace glint
