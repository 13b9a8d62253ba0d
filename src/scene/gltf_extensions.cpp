#include "scene/gltf_extensions.h"

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>

#include "base/error.h"

namespace glint::gltf {
namespace {

/// Sorted, for binary search. Of KHR_texture_basisu only the textures' fallback sources are
/// used (gltf_textures.cpp): no Debian library decodes KTX2.
constexpr std::array<std::string_view, 24> supported = {
    "EXT_mesh_gpu_instancing",
    "EXT_meshopt_compression",
    "EXT_texture_avif",
    "EXT_texture_webp",
    "KHR_animation_pointer",
    "KHR_draco_mesh_compression",
    "KHR_lights_punctual",
    "KHR_materials_anisotropy",
    "KHR_materials_clearcoat",
    "KHR_materials_diffuse_transmission",
    "KHR_materials_dispersion",
    "KHR_materials_emissive_strength",
    "KHR_materials_ior",
    "KHR_materials_iridescence",
    "KHR_materials_pbrSpecularGlossiness",
    "KHR_materials_sheen",
    "KHR_materials_specular",
    "KHR_materials_transmission",
    "KHR_materials_unlit",
    "KHR_materials_variants",
    "KHR_materials_volume",
    "KHR_mesh_quantization",
    "KHR_texture_basisu",
    "KHR_texture_transform",
};

static_assert(std::is_sorted(supported.begin(), supported.end()));

}  // namespace

bool is_supported_extension(std::string_view name) {
    return std::binary_search(supported.begin(), supported.end(), name);
}

std::vector<ExtensionUse> declared_extensions(const nlohmann::json& doc) {
    std::vector<ExtensionUse> out;
    auto add = [&](const char* key, bool required) {
        const auto list = doc.find(key);
        if (list == doc.end() || !list->is_array()) return;
        for (const nlohmann::json& entry : *list) {
            if (!entry.is_string()) continue;
            const std::string name = entry.get<std::string>();
            auto it = std::find_if(out.begin(), out.end(),
                                   [&](const ExtensionUse& e) { return e.name == name; });
            if (it == out.end())
                it = out.insert(out.end(), {name, false, is_supported_extension(name)});
            it->required = it->required || required;
        }
    };
    if (!doc.is_object()) return out;
    add("extensionsUsed", false);
    add("extensionsRequired", true);
    return out;
}

void check_required_extensions(const std::string& name, const std::vector<ExtensionUse>& declared) {
    for (const ExtensionUse& e : declared)
        if (e.required && !e.supported)
            throw Error(name + ": required extension " + e.name + " is not supported");
}

}  // namespace glint::gltf
