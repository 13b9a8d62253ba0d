#pragma once

// Internal to the glTF loader: glTF textures and their images, each image decoded once through
// image_io.

#include <map>
#include <set>
#include <string>
#include <utility>

#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace glint::gltf {

/// Turns glTF textures into scene textures on first use. An image used both as colour (sRGB)
/// and as data (linear) is decoded once for each. A texture's image is the first of its
/// EXT_texture_webp and EXT_texture_avif images that decodes, else its core `source` (the
/// fallback); KHR_texture_basisu (KTX2) images are never decoded.
class TextureTable {
  public:
    TextureTable(const Context& ctx, Scene& scene) : ctx_(ctx), scene_(scene) {}

    /// The scene texture for glTF texture `index` in the given colour space, or -1.
    int get(int index, bool srgb, const std::string& who);

  private:
    /// A glTF image decoded into the scene (image >= 0), or why it could not be (problem).
    struct Decoded {
        int image = -1;
        std::string problem;
    };

    /// The scene image for the texture, or -1; one warning says what was skipped and why. Fails
    /// when the file requires KHR_texture_basisu and the texture has nothing else to use.
    int choose_image(const tinygltf::Texture& tex, const std::string& name, bool srgb);
    /// The `source` of the texture's extension `ext`, or -1 when it has no such extension.
    int extension_source(const tinygltf::Texture& tex, const char* ext,
                         const std::string& name) const;
    bool required(const char* ext) const;
    /// The same message (an image shared by several textures) is given once.
    void warn_once(const std::string& what);
    const Decoded& decode(int source, bool srgb, const std::string& who);

    const Context ctx_;  ///< A copy: a table may outlive the Context it was made with.
    Scene& scene_;
    std::map<std::pair<int, bool>, int> textures_;
    std::map<std::pair<int, bool>, Decoded> images_;
    std::set<std::string> warned_;
};

}  // namespace glint::gltf
