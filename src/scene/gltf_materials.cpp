#include "scene/gltf_materials.h"

#include <map>
#include <utility>

#include "image/image_io.h"

namespace glint::gltf {
namespace {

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
            ctx_.warn(name + ": could not be read; texture ignored");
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
        out.base_color_texture = {textures.get(pbr.baseColorTexture.index, true, who),
                                  pbr.baseColorTexture.texCoord};
        out.metallic_factor = float(pbr.metallicFactor);
        out.roughness_factor = float(pbr.roughnessFactor);
        out.emissive_factor = vec3_or(m.emissiveFactor, glm::vec3(0.0f));
        out.emissive_texture = {textures.get(m.emissiveTexture.index, true, who),
                                m.emissiveTexture.texCoord};
        if (auto it = m.extensions.find("KHR_materials_emissive_strength");
            it != m.extensions.end() && it->second.Has("emissiveStrength"))
            out.emissive_strength = float(it->second.Get("emissiveStrength").GetNumberAsDouble());
        if (m.alphaMode == "MASK")
            out.alpha_mode = AlphaMode::mask;
        else if (m.alphaMode == "BLEND")
            out.alpha_mode = AlphaMode::blend;
        out.alpha_cutoff = float(m.alphaCutoff);
        out.double_sided = m.doubleSided;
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
