#pragma once

// Internal to the glTF loader: glTF textures and their images, each image decoded once through
// image_io.

#include <map>
#include <string>
#include <utility>

#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace glint::gltf {

/// Turns glTF textures into scene textures on first use. An image used both as colour (sRGB)
/// and as data (linear) is decoded once for each.
class TextureTable {
  public:
    TextureTable(const Context& ctx, Scene& scene) : ctx_(ctx), scene_(scene) {}

    /// The scene texture for glTF texture `index` in the given colour space, or -1.
    int get(int index, bool srgb, const std::string& who);

  private:
    int image_index(int source, bool srgb, const std::string& who);

    const Context& ctx_;
    Scene& scene_;
    std::map<std::pair<int, bool>, int> textures_;
    std::map<std::pair<int, bool>, int> images_;
};

}  // namespace glint::gltf
