#include "scene/gltf_animation_pointer.h"

#include <charconv>
#include <nlohmann/json.hpp>

namespace glint::gltf {
namespace {

using Kind = PointerTarget::Kind;

/// The pointer's reference tokens, unescaped (RFC 6901: ~1 is '/', ~0 is '~'); nullopt for one
/// that does not start with '/'.
std::optional<std::vector<std::string>> tokens(const std::string& pointer) {
    if (pointer.empty() || pointer[0] != '/') return std::nullopt;
    std::vector<std::string> out;
    std::string token;
    for (std::size_t i = 1; i <= pointer.size(); ++i) {
        if (i == pointer.size() || pointer[i] == '/') {
            out.push_back(token);
            token.clear();
        } else if (pointer[i] == '~' && i + 1 < pointer.size() &&
                   (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
            token += pointer[++i] == '0' ? '~' : '/';
        } else {
            token += pointer[i];
        }
    }
    return out;
}

std::optional<std::size_t> array_index(const std::string& token, std::size_t size) {
    std::size_t i = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), i);
    if (ec != std::errc() || end != token.data() + token.size() || token.empty() || i >= size)
        return std::nullopt;
    return i;
}

bool is(const std::vector<std::string>& path, std::initializer_list<const char*> want) {
    if (path.size() != want.size()) return false;
    std::size_t k = 0;
    for (const char* w : want)
        if (path[k++] != w) return false;
    return true;
}

/// The texture infos of the core material, as paths below the material.
constexpr const char* core_textures[][2] = {{"pbrMetallicRoughness", "baseColorTexture"},
                                            {"pbrMetallicRoughness", "metallicRoughnessTexture"},
                                            {"normalTexture", nullptr},
                                            {"occlusionTexture", nullptr},
                                            {"emissiveTexture", nullptr}};

/// How many values a KHR_texture_transform property takes.
std::size_t texture_transform_width(const std::string& property) {
    if (property == "offset" || property == "scale") return 2;
    return property == "rotation" ? 1 : 0;
}

/// The width of a material property below the material (core or KHR_texture_transform), 0 for
/// one glint does not animate; `ext_components` for a property inside a material extension.
std::size_t material_width(const std::vector<std::string>& p, std::size_t ext_components) {
    if (is(p, {"pbrMetallicRoughness", "baseColorFactor"})) return 4;
    if (is(p, {"pbrMetallicRoughness", "metallicFactor"}) ||
        is(p, {"pbrMetallicRoughness", "roughnessFactor"}) || is(p, {"alphaCutoff"}) ||
        is(p, {"normalTexture", "scale"}) || is(p, {"occlusionTexture", "strength"}))
        return 1;
    if (is(p, {"emissiveFactor"})) return 3;
    // .../TEXTURE/extensions/KHR_texture_transform/PROPERTY, on a core or extension texture.
    if (p.size() >= 4 && p[p.size() - 3] == "extensions" &&
        p[p.size() - 2] == "KHR_texture_transform") {
        const std::vector<std::string> info(p.begin(), p.end() - 3);
        bool known = info.size() >= 2 && info[0] == "extensions";
        for (const auto& t : core_textures)
            known = known || (t[1] ? is(info, {t[0], t[1]}) : is(info, {t[0]}));
        return known ? texture_transform_width(p.back()) : 0;
    }
    // A factor of a material extension: scalars and colours, 1 to 4 numbers.
    if (p.size() >= 3 && p[0] == "extensions" && p[1].rfind("KHR_materials_", 0) == 0)
        return ext_components >= 1 && ext_components <= 4 ? ext_components : 0;
    return 0;
}

/// Sets obj[path...] = value in a tinygltf Value tree, creating the objects on the way.
void set_value(tinygltf::Value& obj, const std::string* path, std::size_t depth,
               const tinygltf::Value& value) {
    tinygltf::Value::Object members =
        obj.IsObject() ? obj.Get<tinygltf::Value::Object>() : tinygltf::Value::Object{};
    if (depth == 1)
        members[path[0]] = value;
    else
        set_value(members[path[0]], path + 1, depth - 1, value);
    obj = tinygltf::Value(std::move(members));
}

tinygltf::Value to_value(const std::vector<double>& v, std::size_t width) {
    if (width == 1) return tinygltf::Value(v[0]);
    tinygltf::Value::Array a;
    for (double x : v) a.push_back(tinygltf::Value(x));
    return tinygltf::Value(std::move(a));
}

/// The texture info a core texture path names.
tinygltf::TextureInfo* core_texture(tinygltf::Material& m, const std::vector<std::string>& p) {
    if (p[0] == "pbrMetallicRoughness")
        return p[1] == "baseColorTexture" ? &m.pbrMetallicRoughness.baseColorTexture
                                          : &m.pbrMetallicRoughness.metallicRoughnessTexture;
    return p[0] == "emissiveTexture" ? &m.emissiveTexture : nullptr;
}

void write_material(tinygltf::Material& m, const std::vector<std::string>& p,
                    const std::vector<double>& v, std::size_t width) {
    auto& pbr = m.pbrMetallicRoughness;
    if (is(p, {"pbrMetallicRoughness", "baseColorFactor"})) {
        pbr.baseColorFactor = v;
    } else if (is(p, {"pbrMetallicRoughness", "metallicFactor"})) {
        pbr.metallicFactor = v[0];
    } else if (is(p, {"pbrMetallicRoughness", "roughnessFactor"})) {
        pbr.roughnessFactor = v[0];
    } else if (is(p, {"alphaCutoff"})) {
        m.alphaCutoff = v[0];
    } else if (is(p, {"emissiveFactor"})) {
        m.emissiveFactor = v;
    } else if (is(p, {"normalTexture", "scale"})) {
        m.normalTexture.scale = v[0];
    } else if (is(p, {"occlusionTexture", "strength"})) {
        m.occlusionTexture.strength = v[0];
    } else if (p[0] == "extensions") {  // A material extension's property, at any depth.
        set_value(m.extensions[p[1]], p.data() + 2, p.size() - 2, to_value(v, width));
    } else {  // KHR_texture_transform on a core texture: TEXTURE/extensions/EXT/PROPERTY.
        const std::size_t n = p.size() - 3;
        tinygltf::ExtensionMap* ext = nullptr;
        if (p[0] == "normalTexture")
            ext = &m.normalTexture.extensions;
        else if (p[0] == "occlusionTexture")
            ext = &m.occlusionTexture.extensions;
        else if (tinygltf::TextureInfo* info = core_texture(m, p))
            ext = &info->extensions;
        if (ext) set_value((*ext)[p[n + 1]], &p[n + 2], 1, to_value(v, width));
    }
}

}  // namespace

std::optional<PointerTarget> resolve_pointer(const tinygltf::Model& model,
                                             const std::string& pointer,
                                             std::size_t output_components, std::string& why) {
    const auto t = tokens(pointer);
    if (!t || t->size() < 3) {
        why = "is not a pointer to an animatable property";
        return std::nullopt;
    }
    PointerTarget out;
    std::size_t count = 0;
    std::size_t first = 2;  // The first token below the object.
    const std::string& kind = (*t)[0];
    if (kind == "nodes") {
        out.kind = Kind::node;
        count = model.nodes.size();
    } else if (kind == "meshes") {
        out.kind = Kind::mesh;
        count = model.meshes.size();
    } else if (kind == "materials") {
        out.kind = Kind::material;
        count = model.materials.size();
    } else if (kind == "cameras") {
        out.kind = Kind::camera;
        count = model.cameras.size();
    } else if (t->size() >= 5 && kind == "extensions" && (*t)[1] == "KHR_lights_punctual" &&
               (*t)[2] == "lights") {
        out.kind = Kind::light;
        count = model.lights.size();
        first = 4;
    } else {
        why = "targets '" + kind + "', which glint does not animate";
        return std::nullopt;
    }
    const std::optional<std::size_t> index = array_index((*t)[first - 1], count);
    if (!index) {
        static constexpr const char* names[] = {"node", "mesh", "material", "camera", "light"};
        why = std::string("names ") + names[int(out.kind)] + " " + (*t)[first - 1] +
              ", which does not exist";
        return std::nullopt;
    }
    out.index = *index;
    out.path.assign(t->begin() + std::ptrdiff_t(first), t->end());
    const auto& p = out.path;
    switch (out.kind) {
        case Kind::node:
            if (is(p, {"translation"}) || is(p, {"scale"}))
                out.width = 3;
            else if (is(p, {"rotation"}))
                out.width = 4;
            else if (is(p, {"weights"}) && output_components == 1)
                out.width = 1;  // Scalars; the animation reader counts the morph targets.
            break;
        case Kind::mesh:
            out.width = is(p, {"weights"}) && output_components == 1 ? 1 : 0;
            break;
        case Kind::material:
            out.width = material_width(p, output_components);
            break;
        case Kind::camera:
            if (is(p, {"perspective", "yfov"}) || is(p, {"perspective", "aspectRatio"}) ||
                is(p, {"perspective", "znear"}) || is(p, {"perspective", "zfar"}) ||
                is(p, {"orthographic", "xmag"}) || is(p, {"orthographic", "ymag"}) ||
                is(p, {"orthographic", "znear"}) || is(p, {"orthographic", "zfar"}))
                out.width = 1;
            break;
        case Kind::light:
            if (is(p, {"color"}))
                out.width = 3;
            else if (is(p, {"intensity"}) || is(p, {"range"}) ||
                     is(p, {"spot", "innerConeAngle"}) || is(p, {"spot", "outerConeAngle"}))
                out.width = 1;
            break;
    }
    if (out.width == 0) {
        why = "is not a property glint animates";
        return std::nullopt;
    }
    return out;
}

void write_pointer(tinygltf::Model& model, const PointerTarget& target,
                   const std::vector<double>& v) {
    const auto& p = target.path;
    switch (target.kind) {
        case Kind::node: {
            tinygltf::Node& n = model.nodes[target.index];
            if (p[0] == "translation")
                n.translation = v;
            else if (p[0] == "rotation")
                n.rotation = v;
            else if (p[0] == "scale")
                n.scale = v;
            else
                n.weights = v;
            break;
        }
        case Kind::mesh:
            model.meshes[target.index].weights = v;
            break;
        case Kind::material:
            write_material(model.materials[target.index], p, v, target.width);
            break;
        case Kind::camera: {
            tinygltf::Camera& c = model.cameras[target.index];
            const std::string& what = p[1];
            if (p[0] == "perspective") {
                if (what == "yfov") c.perspective.yfov = v[0];
                if (what == "aspectRatio") c.perspective.aspectRatio = v[0];
                if (what == "znear") c.perspective.znear = v[0];
                if (what == "zfar") c.perspective.zfar = v[0];
            } else {
                if (what == "xmag") c.orthographic.xmag = v[0];
                if (what == "ymag") c.orthographic.ymag = v[0];
                if (what == "znear") c.orthographic.znear = v[0];
                if (what == "zfar") c.orthographic.zfar = v[0];
            }
            break;
        }
        case Kind::light: {
            tinygltf::Light& l = model.lights[target.index];
            if (p[0] == "color")
                l.color = v;
            else if (p[0] == "intensity")
                l.intensity = v[0];
            else if (p[0] == "range")
                l.range = v[0];
            else if (p[1] == "innerConeAngle")
                l.spot.innerConeAngle = v[0];
            else
                l.spot.outerConeAngle = v[0];
            break;
        }
    }
}

bool keep_pointer_channels(nlohmann::json& doc) {
    bool changed = false;
    if (!doc.is_object() || !doc.contains("animations") || !doc["animations"].is_array())
        return false;
    for (nlohmann::json& anim : doc["animations"]) {
        if (!anim.is_object() || !anim.contains("channels") || !anim["channels"].is_array())
            continue;
        for (nlohmann::json& ch : anim["channels"]) {
            if (!ch.is_object() || !ch.contains("target") || !ch["target"].is_object()) continue;
            nlohmann::json& target = ch["target"];
            if (target.contains("node") || !target.contains("path") || target["path"] != "pointer")
                continue;
            target["node"] = -1;
            changed = true;
        }
    }
    return changed;
}

}  // namespace glint::gltf
