#include "scene/gltf_materials.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <utility>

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

/// obj[key], or a null value when obj is not an object or has no such key (tinygltf's Get
/// asserts on non-objects).
const tinygltf::Value& member(const tinygltf::Value& obj, const char* key) {
    static const tinygltf::Value null;
    return obj.Has(key) ? obj.Get(key) : null;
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

/// A JSON number as float, or `fallback` when the value is missing or not a number.
float number_or(const tinygltf::Value& v, float fallback) {
    return v.IsNumber() ? float(v.GetNumberAsDouble()) : fallback;
}

/// A JSON number as int, saturated to the int range (a cast of 1e10 would be undefined), or
/// `fallback` when the value is missing or not a number.
int int_or(const tinygltf::Value& v, int fallback) {
    if (!v.IsNumber()) return fallback;
    const double d = std::floor(v.GetNumberAsDouble());
    if (!(d > double(std::numeric_limits<int>::min()))) return std::numeric_limits<int>::min();
    if (!(d < double(std::numeric_limits<int>::max()))) return std::numeric_limits<int>::max();
    return int(d);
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
                             to_filter(s.minFilter), to_mip_filter(s.minFilter)};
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

    const Context& ctx_;
    Scene& scene_;
    std::map<std::pair<int, bool>, int> textures_;
    std::map<std::pair<int, bool>, int> images_;
};

/// A slot's texture reference with its KHR_texture_transform, which may also override texCoord.
/// The matrix is translation x rotation x scale, as the extension defines it.
TextureRef texture_ref(TextureTable& textures, int index, int texcoord,
                       const tinygltf::ExtensionMap& extensions, bool srgb,
                       const std::string& who) {
    TextureRef ref{textures.get(index, srgb, who), texcoord};
    auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end()) return ref;
    const tinygltf::Value& t = it->second;
    auto pair = [&](const char* key, glm::vec2 fallback) {
        if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return fallback;
        return glm::vec2(number_or(t.Get(key).Get(0), fallback.x),
                         number_or(t.Get(key).Get(1), fallback.y));
    };
    const glm::vec2 offset = pair("offset", glm::vec2(0.0f));
    const glm::vec2 scale = pair("scale", glm::vec2(1.0f));
    const float rotation = number_or(member(t, "rotation"), 0.0f);
    const float c = std::cos(rotation), s = std::sin(rotation);
    ref.uv_row0 = {c * scale.x, s * scale.y, offset.x};
    ref.uv_row1 = {-s * scale.x, c * scale.y, offset.y};
    if (t.Has("texCoord") && t.Get("texCoord").IsInt())
        ref.texcoord = t.Get("texCoord").GetNumberAsInt();
    return ref;
}

TextureRef texture_ref(TextureTable& textures, const tinygltf::TextureInfo& info, bool srgb,
                       const std::string& who) {
    return texture_ref(textures, info.index, info.texCoord, info.extensions, srgb, who);
}

/// A textureInfo object inside a material extension, which tinygltf leaves as a JSON value.
TextureRef texture_ref(TextureTable& textures, const tinygltf::Value& ext, const char* key,
                       bool srgb, const std::string& who) {
    const tinygltf::Value& info = member(ext, key);
    if (!info.IsObject()) return {};
    const int index = int_or(member(info, "index"), -1);
    const int texcoord = int_or(member(info, "texCoord"), 0);
    tinygltf::ExtensionMap extensions;
    if (const tinygltf::Value& e = member(info, "extensions"); e.IsObject())
        for (const std::string& name : e.Keys()) extensions[name] = e.Get(name);
    return texture_ref(textures, index, texcoord, extensions, srgb, who);
}

glm::vec3 vec3_or(const std::vector<double>& v, glm::vec3 fallback) {
    return v.size() == 3 ? glm::vec3(v[0], v[1], v[2]) : fallback;
}

/// A non-negative finite factor, or the default with a warning.
float checked_factor(const Context& ctx, const tinygltf::Value& ext, const char* key,
                     float fallback, const std::string& who) {
    const tinygltf::Value& v = member(ext, key);
    if (v.Type() == tinygltf::NULL_TYPE) return fallback;
    const float f = number_or(v, -1.0f);
    if (f >= 0.0f && std::isfinite(f)) return f;
    ctx.warn(who + ": " + key + " must be a number >= 0; " + number(fallback) + " used");
    return fallback;
}

/// The material extensions glint reads (see supported_extensions in gltf_loader.cpp); each one
/// present is recorded in out.extensions.
void read_extensions(const Context& ctx, TextureTable& textures, const tinygltf::Material& m,
                     const std::string& who, Material& out) {
    for (const auto& [name, ext] : m.extensions) {
        if (name == "KHR_materials_emissive_strength") {
            out.emissive_strength = checked_factor(ctx, ext, "emissiveStrength", 1.0f, who);
        } else if (name == "KHR_materials_unlit") {
            out.unlit = true;
        } else if (name == "KHR_materials_ior") {
            out.ior = number_or(member(ext, "ior"), 1.5f);
            // The extension allows ior >= 1 and, for compatibility, 0; neither 0 nor anything
            // below 1 is a physical dielectric here.
            if (!(out.ior >= 1.0f) || !std::isfinite(out.ior)) {
                ctx.warn(who + ": KHR_materials_ior ior " + number(out.ior) +
                         " is not >= 1; 1.5 used");
                out.ior = 1.5f;
            }
        } else if (name == "KHR_materials_specular") {
            out.specular_factor = checked_factor(ctx, ext, "specularFactor", 1.0f, who);
            out.specular_texture = texture_ref(textures, ext, "specularTexture", false, who);
            const tinygltf::Value& c = member(ext, "specularColorFactor");
            if (c.IsArray() && c.ArrayLen() == 3)
                out.specular_color_factor = {number_or(c.Get(0), 1.0f), number_or(c.Get(1), 1.0f),
                                             number_or(c.Get(2), 1.0f)};
            out.specular_color_texture =
                texture_ref(textures, ext, "specularColorTexture", true, who);
        } else if (name == "KHR_materials_transmission") {
            out.transmission_factor = checked_factor(ctx, ext, "transmissionFactor", 0.0f, who);
            out.transmission_texture =
                texture_ref(textures, ext, "transmissionTexture", false, who);
        } else if (name == "KHR_materials_volume") {
            out.thickness_factor = checked_factor(ctx, ext, "thicknessFactor", 0.0f, who);
            out.attenuation_distance = checked_factor(ctx, ext, "attenuationDistance", 0.0f, who);
            const tinygltf::Value& c = member(ext, "attenuationColor");
            if (c.IsArray() && c.ArrayLen() == 3)
                out.attenuation_color = {number_or(c.Get(0), 1.0f), number_or(c.Get(1), 1.0f),
                                         number_or(c.Get(2), 1.0f)};
            if (member(ext, "thicknessTexture").IsObject())
                ctx.warn(who +
                         ": KHR_materials_volume thicknessTexture is not supported; "
                         "thicknessFactor used");
        } else {
            continue;  // Unsupported: the file-level extensionsUsed check warns once.
        }
        out.extensions.push_back(name);
    }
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
        out.metallic_roughness_texture =
            texture_ref(textures, pbr.metallicRoughnessTexture, false, who);
        const auto& normal = m.normalTexture;
        out.normal_texture =
            texture_ref(textures, normal.index, normal.texCoord, normal.extensions, false, who);
        out.normal_scale = float(normal.scale);
        const auto& occlusion = m.occlusionTexture;
        out.occlusion_texture = texture_ref(textures, occlusion.index, occlusion.texCoord,
                                            occlusion.extensions, false, who);
        out.occlusion_strength = float(occlusion.strength);
        out.emissive_factor = vec3_or(m.emissiveFactor, glm::vec3(0.0f));
        out.emissive_texture = texture_ref(textures, m.emissiveTexture, true, who);
        if (m.alphaMode == "MASK")
            out.alpha_mode = AlphaMode::mask;
        else if (m.alphaMode == "BLEND")
            out.alpha_mode = AlphaMode::blend;
        out.alpha_cutoff = float(m.alphaCutoff);
        out.double_sided = m.doubleSided;
        read_extensions(ctx, textures, m, who, out);
        for (const TextureRef* t :
             {&out.base_color_texture, &out.emissive_texture, &out.metallic_roughness_texture,
              &out.normal_texture, &out.occlusion_texture, &out.specular_texture,
              &out.specular_color_texture, &out.transmission_texture})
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
