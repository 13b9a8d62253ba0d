#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "base/error.h"
#include "check/check_case.h"
#include "check/manifest_settings.h"

namespace glint {

/// A malformed manifest or case (a usage error: exit 2). The message names the manifest, the
/// case and the key.
class ManifestError : public Error {
  public:
    using Error::Error;
};

/// Reads a JSON manifest ({"defaults": {...}, "cases": [...]}, paths relative to it) strictly:
/// unknown keys, wrong types and missing files throw ManifestError. A missing golden is allowed
/// only when `allow_missing_golden` (blessing a new case). "settings" take the render flags of
/// `settable`.
std::vector<CheckCase> load_manifest(const std::filesystem::path& manifest,
                                     bool allow_missing_golden,
                                     std::span<const SettingSpec> settable);

/// The directory convention: every X.gltf / X.glb beside X.golden.exr or X.golden.png, with
/// optional per-case settings (render flags of `settable`) and thresholds in X.check.json.
/// Sorted by name.
std::vector<CheckCase> discover_cases(const std::filesystem::path& dir,
                                      std::span<const SettingSpec> settable);

}  // namespace glint
