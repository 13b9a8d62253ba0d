#include "scene/gltf_textures.h"

#include <filesystem>

#include "image/image_io.h"
#include "image/mipmap.h"

namespace glint::gltf {
namespace {

namespace fs = std::filesystem;

Wrap to_wrap(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return Wrap::clamp_to_edge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return Wrap::mirrored_repeat;
        default:
            return Wrap::repeat;
    }
}

Filter to_filter(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
            return Filter::nearest;
        default:
            return Filter::linear;  // Unset (-1) and every LINEAR variant.
    }
}

/// The mipmap mode of a glTF minFilter; unset (-1) gets trilinear filtering.
MipFilter to_mip_filter(int min_filter) {
    switch (min_filter) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_LINEAR:
            return MipFilter::none;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
            return MipFilter::nearest;
        default:
            return MipFilter::linear;
    }
}

}  // namespace

int TextureTable::get(int index, bool srgb, const std::string& who) {
    if (index < 0) return -1;
    const auto key = std::make_pair(index, srgb);
    if (auto it = textures_.find(key); it != textures_.end()) return it->second;
    int result = -1;
    const auto& model = ctx_.model;
    if (std::size_t(index) >= model.textures.size()) {
        ctx_.fail(who + ": texture " + std::to_string(index) + " does not exist");
    }
    const tinygltf::Texture& tex = model.textures[index];
    const int image = image_index(tex.source, srgb, who);
    if (image >= 0) {
        Texture t;
        t.image = uint32_t(image);
        if (tex.sampler >= 0) {
            if (std::size_t(tex.sampler) >= model.samplers.size())
                ctx_.fail(who + ": sampler " + std::to_string(tex.sampler) + " does not exist");
            const tinygltf::Sampler& s = model.samplers[tex.sampler];
            t.sampler = {to_wrap(s.wrapS), to_wrap(s.wrapT), to_filter(s.magFilter),
                         to_filter(s.minFilter), to_mip_filter(s.minFilter)};
        }
        result = int(scene_.textures.size());
        scene_.textures.push_back(t);
    }
    textures_[key] = result;
    return result;
}

int TextureTable::image_index(int source, bool srgb, const std::string& who) {
    const auto& model = ctx_.model;
    if (source < 0) {
        ctx_.warn(who +
                  ": texture has no image source (extension images are not supported); ignored");
        return -1;
    }
    if (std::size_t(source) >= model.images.size())
        ctx_.fail(who + ": image " + std::to_string(source) + " does not exist");
    const auto key = std::make_pair(source, srgb);
    if (auto it = images_.find(key); it != images_.end()) return it->second;
    const tinygltf::Image& img = model.images[source];
    const std::string name =
        "image " + std::to_string(source) +
        (img.uri.empty() || img.uri.rfind("data:", 0) == 0 ? std::string() : " '" + img.uri + "'");
    int result = -1;
    if (img.image.empty()) {
        // tinygltf leaves the bytes empty when it cannot read an external file.
        std::error_code ec;
        const bool missing =
            !img.uri.empty() && !fs::exists(fs::path(ctx_.file).parent_path() / img.uri, ec);
        ctx_.warn(name + (missing ? ": file not found" : ": could not be read") +
                  "; texture ignored");
    } else {
        try {
            RgbaImage decoded = decode_image(img.image, srgb);
            // Built once here, so that filtered lookups never allocate.
            scene_.mip_levels.push_back(mip_levels(decoded));
            scene_.images.push_back(std::move(decoded));
            result = int(scene_.images.size()) - 1;
        } catch (const Error& e) {
            ctx_.warn(name + ": " + e.what() + "; texture ignored");
        }
    }
    images_[key] = result;
    return result;
}

}  // namespace glint::gltf
