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

using Values = std::vector<double>;

}  // namespace

/// A property at a fixed place below its object, of a fixed width, and how it is written.
struct PointerProperty {
    Kind kind;
    const char* path[2];  ///< The second is null for a property right below the object.
    std::size_t width;    ///< Values per key; 1 for weights, which have one per morph target.
    void (*write)(tinygltf::Model& model, std::size_t index, const Values& v);
};

namespace {

// Every property glint animates whose place is fixed: the resolver and the writer both read it.
const PointerProperty properties[] = {
    {Kind::node,
     {"translation"},
     3,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.nodes[i].translation = v; }},
    {Kind::node,
     {"rotation"},
     4,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.nodes[i].rotation = v; }},
    {Kind::node,
     {"scale"},
     3,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.nodes[i].scale = v; }},
    {Kind::node,
     {"weights"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.nodes[i].weights = v; }},
    {Kind::mesh,
     {"weights"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.meshes[i].weights = v; }},
    {Kind::material,
     {"pbrMetallicRoughness", "baseColorFactor"},
     4,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.materials[i].pbrMetallicRoughness.baseColorFactor = v;
     }},
    {Kind::material,
     {"pbrMetallicRoughness", "metallicFactor"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.materials[i].pbrMetallicRoughness.metallicFactor = v[0];
     }},
    {Kind::material,
     {"pbrMetallicRoughness", "roughnessFactor"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.materials[i].pbrMetallicRoughness.roughnessFactor = v[0];
     }},
    {Kind::material,
     {"emissiveFactor"},
     3,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.materials[i].emissiveFactor = v; }},
    {Kind::material,
     {"alphaCutoff"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.materials[i].alphaCutoff = v[0]; }},
    {Kind::material,
     {"normalTexture", "scale"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.materials[i].normalTexture.scale = v[0];
     }},
    {Kind::material,
     {"occlusionTexture", "strength"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.materials[i].occlusionTexture.strength = v[0];
     }},
    {Kind::camera,
     {"perspective", "yfov"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].perspective.yfov = v[0];
     }},
    {Kind::camera,
     {"perspective", "aspectRatio"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].perspective.aspectRatio = v[0];
     }},
    {Kind::camera,
     {"perspective", "znear"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].perspective.znear = v[0];
     }},
    {Kind::camera,
     {"perspective", "zfar"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].perspective.zfar = v[0];
     }},
    {Kind::camera,
     {"orthographic", "xmag"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].orthographic.xmag = v[0];
     }},
    {Kind::camera,
     {"orthographic", "ymag"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].orthographic.ymag = v[0];
     }},
    {Kind::camera,
     {"orthographic", "znear"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].orthographic.znear = v[0];
     }},
    {Kind::camera,
     {"orthographic", "zfar"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.cameras[i].orthographic.zfar = v[0];
     }},
    {Kind::light,
     {"color"},
     3,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.lights[i].color = v; }},
    {Kind::light,
     {"intensity"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.lights[i].intensity = v[0]; }},
    {Kind::light,
     {"range"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) { m.lights[i].range = v[0]; }},
    {Kind::light,
     {"spot", "innerConeAngle"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.lights[i].spot.innerConeAngle = v[0];
     }},
    {Kind::light,
     {"spot", "outerConeAngle"},
     1,
     [](tinygltf::Model& m, std::size_t i, const Values& v) {
         m.lights[i].spot.outerConeAngle = v[0];
     }},
};

const PointerProperty* fixed_property(Kind kind, const std::vector<std::string>& p) {
    for (const PointerProperty& prop : properties)
        if (prop.kind == kind &&
            (prop.path[1] ? is(p, {prop.path[0], prop.path[1]}) : is(p, {prop.path[0]})))
            return &prop;
    return nullptr;
}

/// The texture infos of the core material, as paths below the material.
constexpr const char* core_textures[][2] = {{"pbrMetallicRoughness", "baseColorTexture"},
                                            {"pbrMetallicRoughness", "metallicRoughnessTexture"},
                                            {"normalTexture", nullptr},
                                            {"occlusionTexture", nullptr},
                                            {"emissiveTexture", nullptr}};

/// The width of a material property the table does not hold, 0 for one glint does not
/// animate: KHR_texture_transform's on a core or extension texture, or (`ext_components`
/// wide) a numeric property of a material extension.
std::size_t material_width(const std::vector<std::string>& p, std::size_t ext_components) {
    // .../TEXTURE/extensions/KHR_texture_transform/PROPERTY.
    if (p.size() >= 4 && p[p.size() - 3] == "extensions" &&
        p[p.size() - 2] == "KHR_texture_transform") {
        const std::vector<std::string> info(p.begin(), p.end() - 3);
        bool known = info.size() >= 2 && info[0] == "extensions";
        for (const auto& t : core_textures)
            known = known || (t[1] ? is(info, {t[0], t[1]}) : is(info, {t[0]}));
        if (!known) return 0;
        if (p.back() == "offset" || p.back() == "scale") return 2;
        return p.back() == "rotation" ? 1 : 0;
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

tinygltf::Value to_value(const Values& v, std::size_t width) {
    if (width == 1) return tinygltf::Value(v[0]);
    tinygltf::Value::Array a;
    for (double x : v) a.push_back(tinygltf::Value(x));
    return tinygltf::Value(std::move(a));
}

/// The extensions of the core texture info a path starts with (null for none).
tinygltf::ExtensionMap* core_texture_extensions(tinygltf::Material& m,
                                                const std::vector<std::string>& p) {
    if (p[0] == "normalTexture") return &m.normalTexture.extensions;
    if (p[0] == "occlusionTexture") return &m.occlusionTexture.extensions;
    if (p[0] == "emissiveTexture") return &m.emissiveTexture.extensions;
    if (p[0] != "pbrMetallicRoughness") return nullptr;
    auto& pbr = m.pbrMetallicRoughness;
    return p[1] == "baseColorTexture" ? &pbr.baseColorTexture.extensions
                                      : &pbr.metallicRoughnessTexture.extensions;
}

/// Writes a material property the table does not hold (see material_width).
void write_material(tinygltf::Material& m, const std::vector<std::string>& p, const Values& v,
                    std::size_t width) {
    if (p[0] == "extensions") {  // A material extension's property, at any depth.
        set_value(m.extensions[p[1]], p.data() + 2, p.size() - 2, to_value(v, width));
    } else if (tinygltf::ExtensionMap* ext = core_texture_extensions(m, p)) {
        // TEXTURE/extensions/KHR_texture_transform/PROPERTY.
        const std::size_t n = p.size() - 3;
        set_value((*ext)[p[n + 1]], &p[n + 2], 1, to_value(v, width));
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
    if ((out.property = fixed_property(out.kind, out.path))) {
        // Weights are scalars, one per morph target, which the animation reader counts.
        const bool weights = out.path[0] == "weights";
        out.width = weights && output_components != 1 ? 0 : out.property->width;
    } else if (out.kind == Kind::material) {
        out.width = material_width(out.path, output_components);
    }
    if (out.width == 0) {
        why = "is not a property glint animates";
        return std::nullopt;
    }
    return out;
}

void write_pointer(tinygltf::Model& model, const PointerTarget& target, const Values& v) {
    if (target.property)
        target.property->write(model, target.index, v);
    else
        write_material(model.materials[target.index], target.path, v, target.width);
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
