#pragma once

// Internal to the glTF loader: which extensions glint reads, checked from the file's JSON before
// tinygltf reads any buffer.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "scene/gltf_loader.h"

namespace glint::gltf {

/// Whether glint reads the extension. Any other in extensionsRequired is refused; in
/// extensionsUsed it is only a warning (the file then renders without it, as glTF allows).
bool is_supported_extension(std::string_view name);

/// The extensions the document declares, extensionsUsed first in its order, then any that only
/// extensionsRequired names; non-string entries are skipped.
std::vector<ExtensionUse> declared_extensions(const nlohmann::json& doc);

/// Throws "<name>: required extension X is not supported" for the first such extension.
void check_required_extensions(const std::string& name, const std::vector<ExtensionUse>& declared);

}  // namespace glint::gltf
