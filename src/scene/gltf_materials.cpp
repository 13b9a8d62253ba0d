#include "scene/gltf_materials.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "scene/gltf_json.h"
#include "scene/gltf_textures.h"

namespace glint::gltf {
namespace {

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

/// Factors a layer extension bounds to [0, 1]: out of range is clamped (the clamped ones are
/// named in one warning per material), anything but a finite number is an error.
class UnitFactors {
  public:
    UnitFactors(const Context& ctx, const std::string& who) : ctx_(ctx), who_(who) {}

    /// ext[key] in [0, 1], or `fallback` when the key is absent.
    float get(const tinygltf::Value& ext, const char* key, float fallback) {
        const tinygltf::Value& v = member(ext, key);
        return v.Type() == tinygltf::NULL_TYPE ? fallback : checked(v, key);
    }

    /// ext[key], N numbers each in [0, 1], or `fallback` when the key is absent.
    template <int N>
    glm::vec<N, float> get(const tinygltf::Value& ext, const char* key,
                           glm::vec<N, float> fallback) {
        const tinygltf::Value& v = member(ext, key);
        if (v.Type() == tinygltf::NULL_TYPE) return fallback;
        if (!v.IsArray() || v.ArrayLen() != N)
            ctx_.fail(who_ + ": " + key + " must be an array of " + std::to_string(N) + " numbers");
        glm::vec<N, float> out;
        for (int i = 0; i < N; ++i)
            out[i] = checked(v.Get(i), std::string(key) + "[" + std::to_string(i) + "]");
        return out;
    }

    /// The one warning naming every factor clamped so far, if any.
    void warn() const {
        if (!clamped_.empty()) ctx_.warn(who_ + ": " + clamped_ + " (the range is [0, 1])");
    }

  private:
    float checked(const tinygltf::Value& v, const std::string& key) {
        const double d = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
        if (!std::isfinite(d)) ctx_.fail(who_ + ": " + key + " must be a finite number");
        const float f = std::clamp(float(d), 0.0f, 1.0f);
        if (f != float(d))
            clamped_ +=
                (clamped_.empty() ? "" : ", ") + key + " " + number(d) + " clamped to " + number(f);
        return f;
    }

    const Context& ctx_;
    const std::string& who_;
    std::string clamped_;
};

/// KHR_materials_clearcoat: weight (R), roughness (G) and the coat's own normal map.
void read_clearcoat(TextureTable& textures, const tinygltf::Value& ext, const std::string& who,
                    UnitFactors& factors, Material& out) {
    out.clearcoat_factor = factors.get(ext, "clearcoatFactor", 0.0f);
    out.clearcoat_texture = texture_ref(textures, ext, "clearcoatTexture", false, who);
    out.clearcoat_roughness_factor = factors.get(ext, "clearcoatRoughnessFactor", 0.0f);
    out.clearcoat_roughness_texture =
        texture_ref(textures, ext, "clearcoatRoughnessTexture", false, who);
    out.clearcoat_normal_texture = texture_ref(textures, ext, "clearcoatNormalTexture", false, who);
    out.clearcoat_normal_scale =
        number_or(member(member(ext, "clearcoatNormalTexture"), "scale"), 1.0f);
}

/// KHR_materials_sheen: colour (RGB, sRGB) and roughness (A).
void read_sheen(TextureTable& textures, const tinygltf::Value& ext, const std::string& who,
                UnitFactors& factors, Material& out) {
    out.sheen_color_factor = factors.get(ext, "sheenColorFactor", glm::vec3(0.0f));
    out.sheen_color_texture = texture_ref(textures, ext, "sheenColorTexture", true, who);
    out.sheen_roughness_factor = factors.get(ext, "sheenRoughnessFactor", 0.0f);
    out.sheen_roughness_texture = texture_ref(textures, ext, "sheenRoughnessTexture", false, who);
}

/// KHR_materials_diffuse_transmission: the share of the diffuse lobe transmitted (A of its
/// linear texture) and the transmitted colour (RGB of its sRGB texture), factors in [0, 1].
void read_diffuse_transmission(TextureTable& textures, const tinygltf::Value& ext,
                               const std::string& who, UnitFactors& factors, Material& out) {
    out.diffuse_transmission_factor = factors.get(ext, "diffuseTransmissionFactor", 0.0f);
    out.diffuse_transmission_texture =
        texture_ref(textures, ext, "diffuseTransmissionTexture", false, who);
    out.diffuse_transmission_color_factor =
        factors.get(ext, "diffuseTransmissionColorFactor", glm::vec3(1.0f));
    out.diffuse_transmission_color_texture =
        texture_ref(textures, ext, "diffuseTransmissionColorTexture", true, who);
}

/// KHR_materials_dispersion: 20 / Abbe number, any finite value >= 0 (0 = none); anything else
/// warns and leaves 0.
void read_dispersion(const Context& ctx, const tinygltf::Value& ext, const std::string& who,
                     Material& out) {
    const tinygltf::Value& v = member(ext, "dispersion");
    if (v.Type() == tinygltf::NULL_TYPE) return;
    const double d = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
    const float f = float(d);
    if (f >= 0.0f && std::isfinite(f)) {
        out.dispersion = f;
        return;
    }
    ctx.warn(who + ": KHR_materials_dispersion dispersion " +
             (v.IsNumber() ? number(d) + " is not a finite number >= 0" : "must be a number >= 0") +
             "; 0 used");
}

/// KHR_materials_anisotropy: strength in [0, 1], a rotation in radians (any finite number) and
/// a linear texture of direction (RG) and strength (B).
void read_anisotropy(const Context& ctx, TextureTable& textures, const tinygltf::Value& ext,
                     const std::string& who, UnitFactors& factors, Material& out) {
    out.anisotropy_strength = factors.get(ext, "anisotropyStrength", 0.0f);
    const tinygltf::Value& rotation = member(ext, "anisotropyRotation");
    if (rotation.Type() != tinygltf::NULL_TYPE) {
        const double r = rotation.IsNumber() ? rotation.GetNumberAsDouble() : std::nan("");
        if (!std::isfinite(r)) ctx.fail(who + ": anisotropyRotation must be a finite number");
        out.anisotropy_rotation = float(r);
    }
    out.anisotropy_texture = texture_ref(textures, ext, "anisotropyTexture", false, who);
}

/// KHR_materials_iridescence: weight in [0, 1] (R of its texture), the film's index (>= 1; the
/// extension's default 1.3 with a warning otherwise) and its thickness bounds in nm (>= 0),
/// between which G of the thickness texture chooses.
void read_iridescence(const Context& ctx, TextureTable& textures, const tinygltf::Value& ext,
                      const std::string& who, UnitFactors& factors, Material& out) {
    out.iridescence_factor = factors.get(ext, "iridescenceFactor", 0.0f);
    out.iridescence_texture = texture_ref(textures, ext, "iridescenceTexture", false, who);
    const auto finite = [&](const char* key, float fallback) {
        const tinygltf::Value& v = member(ext, key);
        if (v.Type() == tinygltf::NULL_TYPE) return fallback;
        const double d = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
        if (!std::isfinite(d)) ctx.fail(who + ": " + key + " must be a finite number");
        return float(d);
    };
    out.iridescence_ior = finite("iridescenceIor", 1.3f);
    if (out.iridescence_ior < 1.0f) {
        ctx.warn(who + ": iridescenceIor " + number(out.iridescence_ior) + " is below 1; 1.3 used");
        out.iridescence_ior = 1.3f;
    }
    out.iridescence_thickness_min = std::max(0.0f, finite("iridescenceThicknessMinimum", 100.0f));
    out.iridescence_thickness_max = std::max(0.0f, finite("iridescenceThicknessMaximum", 400.0f));
    out.iridescence_thickness_texture =
        texture_ref(textures, ext, "iridescenceThicknessTexture", false, who);
}

/// KHR_materials_pbrSpecularGlossiness, which replaces the metallic-roughness model: its
/// diffuse becomes the base colour,
/// whose alpha it also is; specular and glossiness stay per texel (SpecularGlossiness).
void read_specular_glossiness(TextureTable& textures, const tinygltf::Value& ext,
                              const std::string& who, UnitFactors& factors, Material& out) {
    SpecularGlossiness sg;
    out.base_color_factor = factors.get(ext, "diffuseFactor", glm::vec4(1.0f));
    out.base_color_texture = texture_ref(textures, ext, "diffuseTexture", true, who);
    sg.specular_factor = factors.get(ext, "specularFactor", glm::vec3(1.0f));
    sg.glossiness_factor = factors.get(ext, "glossinessFactor", 1.0f);
    sg.specular_glossiness_texture =
        texture_ref(textures, ext, "specularGlossinessTexture", true, who);
    // What `glint info` shows; shading converts per point (render/specular_glossiness.h).
    out.metallic_factor = 0.0f;
    out.roughness_factor = 1.0f - sg.glossiness_factor;
    out.specular_glossiness = sg;
}

/// The material extensions glint reads (see the supported list in gltf_extensions.cpp); each one
/// present is recorded in out.extensions.
void read_extensions(const Context& ctx, TextureTable& textures, const tinygltf::Material& m,
                     const std::string& who, Material& out) {
    UnitFactors factors(ctx, who);
    // The metallic-roughness extensions' "Exclusions": none may be used beside specular-
    // glossiness (whose F0 is its own specular colour) or unlit (which reflects nothing). A
    // file that does anyway gets the excluding extension's model, and one warning per ignored
    // extension.
    const char* excluding = m.extensions.count("KHR_materials_unlit") ? "KHR_materials_unlit"
                            : m.extensions.count("KHR_materials_pbrSpecularGlossiness")
                                ? "KHR_materials_pbrSpecularGlossiness"
                                : nullptr;
    static constexpr std::array<std::string_view, 10> excluded = {
        "KHR_materials_clearcoat",    "KHR_materials_sheen",  "KHR_materials_iridescence",
        "KHR_materials_anisotropy",   "KHR_materials_ior",    "KHR_materials_specular",
        "KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_diffuse_transmission",
        "KHR_materials_dispersion"};
    for (const auto& [name, ext] : m.extensions) {
        if (excluding && std::find(excluded.begin(), excluded.end(), name) != excluded.end()) {
            ctx.warn(who + ": " + name + " is ignored beside " + excluding +
                     " (the extensions exclude each other)");
            continue;
        }
        if (name == "KHR_materials_pbrSpecularGlossiness") {
            read_specular_glossiness(textures, ext, who, factors, out);
        } else if (name == "KHR_materials_clearcoat") {
            read_clearcoat(textures, ext, who, factors, out);
        } else if (name == "KHR_materials_sheen") {
            read_sheen(textures, ext, who, factors, out);
        } else if (name == "KHR_materials_iridescence") {
            read_iridescence(ctx, textures, ext, who, factors, out);
        } else if (name == "KHR_materials_anisotropy") {
            read_anisotropy(ctx, textures, ext, who, factors, out);
        } else if (name == "KHR_materials_emissive_strength") {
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
        } else if (name == "KHR_materials_diffuse_transmission") {
            read_diffuse_transmission(textures, ext, who, factors, out);
        } else if (name == "KHR_materials_dispersion") {
            read_dispersion(ctx, ext, who, out);
        } else if (name == "KHR_materials_volume") {
            out.thickness_factor = checked_factor(ctx, ext, "thicknessFactor", 0.0f, who);
            // The schema wants a distance > 0; without one there is no absorption (infinity).
            const tinygltf::Value& d = member(ext, "attenuationDistance");
            if (d.Type() != tinygltf::NULL_TYPE) {
                const float distance = number_or(d, -1.0f);
                if (distance > 0.0f && std::isfinite(distance))
                    out.attenuation_distance = distance;
                else
                    ctx.warn(who + ": KHR_materials_volume attenuationDistance " +
                             (d.IsNumber() ? number(distance) + " is not > 0" : "is not a number") +
                             "; no absorption");
            }
            out.attenuation_color = factors.get<3>(ext, "attenuationColor", glm::vec3(1.0f));
            // thicknessTexture stands in for the geometry a rasterizer does not trace; glint
            // follows the real mesh, so it is not needed (materials.md).
        } else {
            continue;  // Unsupported: the file-level extensionsUsed check warns once.
        }
        out.extensions.push_back(name);
    }
    factors.warn();
}

/// The materials' pass: fills scene.materials, asking `textures` for each texture it meets.
void read_materials(const Context& ctx, Scene& scene, TextureTable& textures) {
    scene.materials.clear();
    for (std::size_t i = 0; i < ctx.model.materials.size(); ++i) {
        const tinygltf::Material& m = ctx.model.materials[i];
        const std::string who =
            "material " + std::to_string(i) + (m.name.empty() ? "" : " '" + m.name + "'");
        const auto& pbr = m.pbrMetallicRoughness;
        Material out;
        out.name = m.name;
        // Specular-glossiness replaces this model; its textures are not even decoded then.
        if (!m.extensions.count("KHR_materials_pbrSpecularGlossiness")) {
            if (pbr.baseColorFactor.size() == 4)
                out.base_color_factor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                         pbr.baseColorFactor[2], pbr.baseColorFactor[3]};
            out.base_color_texture = texture_ref(textures, pbr.baseColorTexture, true, who);
            out.metallic_factor = float(pbr.metallicFactor);
            out.roughness_factor = float(pbr.roughnessFactor);
            out.metallic_roughness_texture =
                texture_ref(textures, pbr.metallicRoughnessTexture, false, who);
        }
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
        const TextureRef none;
        const TextureRef& specular_glossiness =
            out.specular_glossiness ? out.specular_glossiness->specular_glossiness_texture : none;
        for (const TextureRef* t : std::initializer_list<const TextureRef*>{
                 &out.base_color_texture, &out.emissive_texture, &out.metallic_roughness_texture,
                 &out.normal_texture, &out.occlusion_texture, &out.specular_texture,
                 &out.specular_color_texture, &out.transmission_texture,
                 &out.diffuse_transmission_texture, &out.diffuse_transmission_color_texture,
                 &out.clearcoat_texture, &out.clearcoat_roughness_texture,
                 &out.clearcoat_normal_texture, &out.sheen_color_texture,
                 &out.sheen_roughness_texture, &specular_glossiness})
            if (t->texture >= 0 && (t->texcoord < 0 || t->texcoord > 1))
                ctx.warn(who + ": TEXCOORD_" + std::to_string(t->texcoord) +
                         " is not supported; TEXCOORD_0 used");
        scene.materials.push_back(std::move(out));
    }
    Material fallback;  // glTF's default material: white, metallic 1, roughness 1.
    fallback.name = "(default)";
    scene.materials.push_back(fallback);
}

/// The images the materials' pass will ask for, in its order: the pass run once into a scratch
/// scene, quietly, by a table that records each image instead of decoding it. A pass that
/// fails stops the list there; the real pass meets the same problem and reports it.
std::vector<ImageKey> images_asked_for(const Context& ctx) {
    std::vector<std::string> ignored;
    const Context quiet{ctx.model, ctx.file, ignored};
    Scene scratch;
    TextureTable plan(quiet, scratch, TextureTable::Mode::plan);
    try {
        read_materials(quiet, scratch, plan);
    } catch (const Error&) {
    }
    return plan.asked_for();
}

}  // namespace

void load_materials(const Context& ctx, Scene& scene, TextureTable* kept, int threads) {
    std::optional<TextureTable> own;
    TextureTable& textures = kept ? *kept : own.emplace(ctx, scene);
    // Decoding and mipmapping the images is most of a textured file's load time, and each image
    // is independent of the others: they are decoded together first, then handed out by the
    // same pass, in the same order, as if each were decoded where it is met.
    textures.decode_ahead(images_asked_for(ctx), threads);
    read_materials(ctx, scene, textures);
}

}  // namespace glint::gltf
