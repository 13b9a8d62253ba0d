#include "scene/gltf_materials.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <utility>

#include "image/image_io.h"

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

/// Turns glTF textures into scene textures on first use. An image used both as colour (sRGB)
/// and as data (linear) is decoded once for each.
class TextureTable {
  public:
    TextureTable(const Context& ctx, Scene& scene) : ctx_(ctx), scene_(scene) {}

    /// The scene texture for glTF texture `index` in the given colour space, or -1.
    int get(int index, bool srgb, const std::string& who) {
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
                             to_filter(s.minFilter)};
            }
            result = int(scene_.textures.size());
            scene_.textures.push_back(t);
        }
        textures_[key] = result;
        return result;
    }

  private:
    int image_index(int source, bool srgb, const std::string& who) {
        const auto& model = ctx_.model;
        if (source < 0) {
            ctx_.warn(
                who +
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
            (img.uri.empty() || img.uri.rfind("data:", 0) == 0 ? std::string()
                                                               : " '" + img.uri + "'");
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
                scene_.images.push_back(decode_image(img.image, srgb));
                result = int(scene_.images.size()) - 1;
            } catch (const Error& e) {
                ctx_.warn(name + ": " + e.what() + "; texture ignored");
            }
        }
        images_[key] = result;
        return result;
    }

    const Context& ctx_;
    Scene& scene_;
    std::map<std::pair<int, bool>, int> textures_;
    std::map<std::pair<int, bool>, int> images_;
};

/// A slot's texture reference with its KHR_texture_transform, which may also override texCoord.
/// The matrix is translation x rotation x scale, as the extension defines it.
TextureRef texture_ref(TextureTable& textures, const tinygltf::TextureInfo& info, bool srgb,
                       const std::string& who) {
    TextureRef ref{textures.get(info.index, srgb, who), info.texCoord};
    auto it = info.extensions.find("KHR_texture_transform");
    if (it == info.extensions.end()) return ref;
    const tinygltf::Value& t = it->second;
    auto number = [&](const tinygltf::Value& v, float fallback) {
        return v.IsNumber() ? float(v.GetNumberAsDouble()) : fallback;
    };
    auto pair = [&](const char* key, glm::vec2 fallback) {
        if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return fallback;
        return glm::vec2(number(t.Get(key).Get(0), fallback.x),
                         number(t.Get(key).Get(1), fallback.y));
    };
    const glm::vec2 offset = pair("offset", glm::vec2(0.0f));
    const glm::vec2 scale = pair("scale", glm::vec2(1.0f));
    const float rotation = t.Has("rotation") ? number(t.Get("rotation"), 0.0f) : 0.0f;
    const float c = std::cos(rotation), s = std::sin(rotation);
    ref.uv_row0 = {c * scale.x, s * scale.y, offset.x};
    ref.uv_row1 = {-s * scale.x, c * scale.y, offset.y};
    if (t.Has("texCoord") && t.Get("texCoord").IsInt())
        ref.texcoord = t.Get("texCoord").GetNumberAsInt();
    return ref;
}

glm::vec3 vec3_or(const std::vector<double>& v, glm::vec3 fallback) {
    return v.size() == 3 ? glm::vec3(v[0], v[1], v[2]) : fallback;
}

}  // namespace

void load_materials(const Context& ctx, Scene& scene) {
    TextureTable textures(ctx, scene);
    for (std::size_t i = 0; i < ctx.model.materials.size(); ++i) {
        const tinygltf::Material& m = ctx.model.materials[i];
        const std::string who =
            "material " + std::to_string(i) + (m.name.empty() ? "" : " '" + m.name + "'");
        const auto& pbr = m.pbrMetallicRoughness;
        Material out;
        out.name = m.name;
        if (pbr.baseColorFactor.size() == 4)
            out.base_color_factor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                     pbr.baseColorFactor[2], pbr.baseColorFactor[3]};
        out.base_color_texture = texture_ref(textures, pbr.baseColorTexture, true, who);
        out.metallic_factor = float(pbr.metallicFactor);
        out.roughness_factor = float(pbr.roughnessFactor);
        out.emissive_factor = vec3_or(m.emissiveFactor, glm::vec3(0.0f));
        out.emissive_texture = texture_ref(textures, m.emissiveTexture, true, who);
        if (auto it = m.extensions.find("KHR_materials_emissive_strength");
            it != m.extensions.end() && it->second.Has("emissiveStrength"))
            out.emissive_strength = float(it->second.Get("emissiveStrength").GetNumberAsDouble());
        if (m.alphaMode == "MASK")
            out.alpha_mode = AlphaMode::mask;
        else if (m.alphaMode == "BLEND")
            out.alpha_mode = AlphaMode::blend;
        out.alpha_cutoff = float(m.alphaCutoff);
        out.double_sided = m.doubleSided;
        out.unlit = m.extensions.count("KHR_materials_unlit") > 0;
        if (auto it = m.extensions.find("KHR_materials_specular");
            it != m.extensions.end() && it->second.Has("specularFactor"))
            out.specular_factor = float(it->second.Get("specularFactor").GetNumberAsDouble());
        for (const TextureRef* t : {&out.base_color_texture, &out.emissive_texture})
            if (t->texture >= 0 && (t->texcoord < 0 || t->texcoord > 1))
                ctx.warn(who + ": TEXCOORD_" + std::to_string(t->texcoord) +
                         " is not supported; TEXCOORD_0 used");
        scene.materials.push_back(std::move(out));
    }
    Material fallback;  // glTF's default material: white, metallic 1, roughness 1.
    fallback.name = "(default)";
    scene.materials.push_back(fallback);
}

}  // namespace glint::gltf
