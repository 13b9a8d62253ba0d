#pragma once

// Internal to the glTF loader: materials, with their textures decoded through image_io.

#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace glint::gltf {

class TextureTable;

/// Fills scene.materials (the file's, then a default one last), scene.textures and
/// scene.images. Images that cannot be read or decoded are warned about and left out; the
/// material slot then behaves as if it had no texture. With `textures`, a table kept from an
/// earlier call, the materials are read again (as an animation changed them) and the images
/// already decoded are not decoded again. The images are decoded on `threads` threads (0 = all
/// the hardware has); the scene is the same for any number.
void load_materials(const Context& ctx, Scene& scene, TextureTable* textures = nullptr,
                    int threads = 0);

}  // namespace glint::gltf
