#pragma once

// Internal to the glTF loader: materials, with their textures decoded through image_io.

#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace glint::gltf {

/// Fills scene.materials (the file's, then a default one last), scene.textures and
/// scene.images. Images that cannot be read or decoded are warned about and left out; the
/// material slot then behaves as if it had no texture.
void load_materials(const Context& ctx, Scene& scene);

}  // namespace glint::gltf
