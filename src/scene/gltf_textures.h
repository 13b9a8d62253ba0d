#pragma once

// Internal to the glTF loader: glTF textures and their images, each image decoded once through
// image_io.

#include <map>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "scene/gltf_context.h"
#include "scene/scene.h"

namespace glint::gltf {

/// A glTF image in a colour space: its index, and whether its colour channels are sRGB.
using ImageKey = std::pair<int, bool>;

/// Turns glTF textures into scene textures on first use. An image used both as colour (sRGB)
/// and as data (linear) is decoded once for each. A texture's image is the first of its
/// EXT_texture_webp and EXT_texture_avif images that decodes, else its core `source` (the
/// fallback); KHR_texture_basisu (KTX2) images are never decoded.
class TextureTable {
  public:
    /// decode: images are decoded as they are asked for. plan: none is; each image asked for is
    /// recorded (asked_for()) and taken as decoded, into a scratch scene.
    enum class Mode { decode, plan };

    TextureTable(const Context& ctx, Scene& scene, Mode mode = Mode::decode)
        : ctx_(ctx), scene_(scene), mode_(mode) {}

    /// The scene texture for glTF texture `index` in the given colour space, or -1.
    int get(int index, bool srgb, const std::string& who);

    /// Decodes these images (and their mipmaps) on `threads` threads (0 = all), ahead of the
    /// get() calls that ask for them, which then take them in their own order: the scene does
    /// not depend on the number of threads. Images already decoded, and those whose bytes cannot
    /// be found, are left to get(), which reports the problem where it meets it.
    void decode_ahead(const std::vector<ImageKey>& images, int threads);

    /// Plan mode: the images asked for, first request first.
    const std::vector<ImageKey>& asked_for() const { return asked_for_; }

  private:
    /// A glTF image decoded into the scene (image >= 0), or why it could not be (problem).
    struct Decoded {
        int image = -1;
        std::string problem;
    };
    /// An image decoded with its mipmaps, not yet in the scene, or the decoder's error.
    struct Prepared {
        RgbaImage image;
        std::vector<RgbaImage> mips;
        std::string error;
    };
    static Prepared prepare(std::span<const unsigned char> bytes, bool srgb);
    /// The encoded bytes of image `source` (empty when tinygltf could not read its file).
    std::span<const unsigned char> image_bytes(int source, const std::string& who) const;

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
    std::map<ImageKey, Decoded> images_;
    std::map<ImageKey, Prepared> ahead_;  ///< decode_ahead()'s images, until get() takes them.
    std::set<std::string> warned_;
    Mode mode_;
    std::vector<ImageKey> asked_for_;
};

}  // namespace glint::gltf
