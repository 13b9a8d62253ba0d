#include "scene/gltf_textures.h"

#include <algorithm>
#include <filesystem>

#include "base/parallel_for.h"
#include "image/image_io.h"
#include "image/mipmap.h"
#include "scene/gltf_accessors.h"
#include "scene/gltf_json.h"

namespace glint::gltf {
namespace {

namespace fs = std::filesystem;

/// Its images are KTX2 (Basis Universal), which no Debian library decodes: only the texture's
/// fallback source is used.
constexpr const char* basisu = "KHR_texture_basisu";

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

/// "image N 'uri'", as messages name an image (the uri only for an external file).
std::string image_name(const tinygltf::Image& img, int source) {
    return "image " + std::to_string(source) +
           (img.uri.empty() || img.uri.rfind("data:", 0) == 0 ? std::string()
                                                              : " '" + img.uri + "'");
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
    const int image = choose_image(tex, "texture " + std::to_string(index), srgb);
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

int TextureTable::choose_image(const tinygltf::Texture& tex, const std::string& name, bool srgb) {
    // What was not used and why, for the one warning about this texture.
    std::string skipped;
    auto skip = [&](const std::string& why) { skipped += (skipped.empty() ? "" : "; ") + why; };
    for (const char* ext : {"EXT_texture_webp", "EXT_texture_avif"}) {
        const int source = extension_source(tex, ext, name);
        if (source < 0) continue;
        const Decoded& d = decode(source, srgb, name + ": " + ext);
        if (d.image >= 0) return d.image;
        skip(std::string(ext) + " " + d.problem);
    }
    const int ktx2 = extension_source(tex, basisu, name);
    if (ktx2 >= 0) {
        if (tex.source < 0 && skipped.empty() && required(basisu))
            ctx_.fail(name + ": " + basisu + " image " + std::to_string(ktx2) +
                      " is KTX2, which glint cannot decode (it has no KTX2 decoder), and the "
                      "texture has no fallback source");
        skip(std::string(basisu) + " image " + std::to_string(ktx2) +
             " is KTX2, which glint cannot decode (no KTX2 decoder)");
    }
    if (tex.source < 0) {
        warn_once(name + ": " + (skipped.empty() ? "no image source" : skipped) +
                  (skipped.empty() ? "" : "; no fallback source") + "; texture ignored");
        return -1;
    }
    const Decoded& fallback = decode(tex.source, srgb, name);
    if (skipped.empty()) {
        if (fallback.image < 0) warn_once(fallback.problem + "; texture ignored");
    } else {
        warn_once(name + ": " + skipped + "; " +
                  (fallback.image >= 0 ? "fallback image " + std::to_string(tex.source) + " used"
                                       : "fallback " + fallback.problem + "; texture ignored"));
    }
    return fallback.image;
}

int TextureTable::extension_source(const tinygltf::Texture& tex, const char* ext,
                                   const std::string& name) const {
    const auto it = tex.extensions.find(ext);
    if (it == tex.extensions.end()) return -1;
    const int source = int_or(member(it->second, "source"), -1);
    if (source < 0) ctx_.fail(name + ": " + ext + " has no valid source");
    return source;
}

bool TextureTable::required(const char* ext) const {
    const auto& r = ctx_.model.extensionsRequired;
    return std::find(r.begin(), r.end(), ext) != r.end();
}

void TextureTable::warn_once(const std::string& what) {
    if (warned_.insert(what).second) ctx_.warn(what);
}

std::span<const unsigned char> TextureTable::image_bytes(int source, const std::string& who) const {
    const auto& model = ctx_.model;
    if (std::size_t(source) >= model.images.size())
        ctx_.fail(who + ": image " + std::to_string(source) + " does not exist");
    const tinygltf::Image& img = model.images[source];
    return img.bufferView >= 0
               ? whole_view(ctx_, img.bufferView, who + ": " + image_name(img, source))
               : std::span<const unsigned char>(img.image);
}

TextureTable::Prepared TextureTable::prepare(std::span<const unsigned char> bytes, bool srgb) {
    Prepared p;
    try {
        p.image = decode_image(bytes, srgb);
        // Built once here, so that filtered lookups never allocate.
        p.mips = mip_levels(p.image);
    } catch (const Error& e) {
        p.error = e.what();
    }
    return p;
}

void TextureTable::decode_ahead(const std::vector<ImageKey>& images, int threads) {
    std::vector<std::pair<ImageKey, std::span<const unsigned char>>> jobs;
    for (const ImageKey& key : images) {
        if (images_.count(key) || ahead_.count(key)) continue;
        try {
            const auto bytes = image_bytes(key.first, "image");
            if (!bytes.empty()) jobs.emplace_back(key, bytes);
        } catch (const Error&) {
        }
    }
    if (jobs.size() < 2) return;  // Nothing to share: get() decodes it.
    std::vector<Prepared> done(jobs.size());
    parallel_for_index(int(jobs.size()), threads > 0 ? threads : hardware_threads(), [&](int i) {
        done[std::size_t(i)] =
            prepare(jobs[std::size_t(i)].second, jobs[std::size_t(i)].first.second);
    });
    for (std::size_t i = 0; i < jobs.size(); ++i) ahead_.emplace(jobs[i].first, std::move(done[i]));
}

const TextureTable::Decoded& TextureTable::decode(int source, bool srgb, const std::string& who) {
    const auto key = std::make_pair(source, srgb);
    if (auto it = images_.find(key); it != images_.end()) return it->second;
    if (mode_ == Mode::plan) {
        asked_for_.push_back(key);
        return images_[key] = Decoded{0, {}};  // Taken as decoded: the plan goes on as if.
    }
    const std::span<const unsigned char> bytes = image_bytes(source, who);
    const tinygltf::Image& img = ctx_.model.images[source];
    const std::string name = image_name(img, source);
    Decoded result;
    if (bytes.empty()) {
        // tinygltf leaves the bytes empty when it cannot read an external file.
        std::error_code ec;
        const bool missing =
            !img.uri.empty() && !fs::exists(fs::path(ctx_.file).parent_path() / img.uri, ec);
        result.problem = name + (missing ? ": file not found" : ": could not be read");
    } else {
        auto ahead = ahead_.extract(key);
        Prepared p = ahead ? std::move(ahead.mapped()) : prepare(bytes, srgb);
        if (p.error.empty()) {
            scene_.mip_levels.push_back(std::move(p.mips));
            scene_.images.push_back(std::move(p.image));
            result.image = int(scene_.images.size()) - 1;
        } else {
            result.problem = name + ": " + p.error;
        }
    }
    return images_[key] = result;
}

}  // namespace glint::gltf
