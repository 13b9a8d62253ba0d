#pragma once

// Internal to the glTF loader: reading a .gltf or .glb file into a tinygltf model.

#include <tiny_gltf.h>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace glint::gltf {

/// Reads and parses the file, JSON or GLB as its first bytes say. The GLB container is checked
/// here before tinygltf sees it, so that a broken one gets a precise message. Images are kept
/// encoded (decoding is left to the materials that use them). Throws the one-line Error
/// "<file>: <what>"; tinygltf's warnings are appended to `warnings` as "<file>: <what>".
/// The extensions the file declares go to `declared`, when given (read from the JSON that the
/// required-extension check parses anyway).
tinygltf::Model read_model(const std::filesystem::path& file, std::vector<std::string>& warnings,
                           std::vector<ExtensionUse>* declared = nullptr);

}  // namespace glint::gltf
