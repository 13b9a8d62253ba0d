#pragma once

#include <filesystem>

namespace glint {

/// Copies a new render over its golden atomically (a temporary beside the golden, then a rename),
/// so an interrupted bless leaves the old golden intact. Throws Error.
void bless(const std::filesystem::path& render, const std::filesystem::path& golden);

}  // namespace glint
