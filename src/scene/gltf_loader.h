#pragma once

#include <filesystem>

#include "scene/scene.h"

namespace glint {

/// What to take from a glTF file.
struct LoadOptions {
    int scene = -1;  ///< Index of the glTF scene; -1 = the file's default scene.
};

/// Loads a .gltf or .glb file (told apart by content, not extension) and flattens the chosen
/// scene into world space. Throws Error naming the file and the problem; recoverable oddities
/// (skipped primitives, unreadable optional textures) are recorded in Scene::warnings.
Scene load_gltf(const std::filesystem::path& file, const LoadOptions& options = {});

}  // namespace glint
