#include "scene/gltf_variants.h"

#include <optional>

#include "scene/gltf_choice.h"
#include "scene/gltf_json.h"

namespace glint::gltf {
namespace {

constexpr const char* variants_extension = "KHR_materials_variants";

/// A JSON value as a message shows an index: the number, or what it is instead.
std::string index_text(const tinygltf::Value& v) {
    if (v.IsNumber()) return number(v.GetNumberAsDouble());
    return v.Type() == tinygltf::NULL_TYPE ? "(missing)" : "(not a number)";
}

/// The material primitive `prim`'s mappings give `variant` (nullopt: none, or no variant
/// chosen), after checking every mapping. `who` names the primitive.
std::optional<int> mapped_material(const Context& ctx, const tinygltf::Primitive& prim,
                                   std::size_t variants, std::optional<std::size_t> variant,
                                   const std::string& who) {
    const auto ext = prim.extensions.find(variants_extension);
    if (ext == prim.extensions.end()) return std::nullopt;
    const tinygltf::Value& mappings = member(ext->second, "mappings");
    if (!mappings.IsArray()) ctx.fail(who + ": " + variants_extension + " has no mappings array");
    std::optional<int> out;
    for (std::size_t i = 0; i < mappings.ArrayLen(); ++i) {
        const std::string where = who + ": " + variants_extension + " mapping " + std::to_string(i);
        const tinygltf::Value& mapping = mappings.Get(int(i));
        const tinygltf::Value& material = member(mapping, "material");
        const auto m = index_below(material, double(ctx.model.materials.size()));
        if (!m) ctx.fail(where + ": material " + index_text(material) + " does not exist");
        const tinygltf::Value& listed = member(mapping, "variants");
        if (!listed.IsArray()) ctx.fail(where + ": variants is not an array");
        for (std::size_t k = 0; k < listed.ArrayLen(); ++k) {
            const tinygltf::Value& v = listed.Get(int(k));
            const auto index = index_below(v, double(variants));
            if (!index)
                ctx.fail(where + ": variant " + index_text(v) + " does not exist (the file has " +
                         std::to_string(variants) + " variants)");
            if (!out && index == variant) out = int(*m);
        }
    }
    return out;
}

}  // namespace

std::vector<std::string> variant_names(const Context& ctx) {
    std::vector<std::string> out;
    const auto ext = ctx.model.extensions.find(variants_extension);
    if (ext == ctx.model.extensions.end()) return out;
    const tinygltf::Value& variants = member(ext->second, "variants");
    if (!variants.IsArray()) ctx.fail(std::string(variants_extension) + " has no variants array");
    for (std::size_t i = 0; i < variants.ArrayLen(); ++i) {
        const tinygltf::Value& name = member(variants.Get(int(i)), "name");
        out.push_back(name.IsString() ? name.Get<std::string>() : std::string());
    }
    return out;
}

void apply_variant(const Context& ctx, const std::vector<std::string>& names,
                   const std::string& choice, tinygltf::Model& model) {
    std::optional<std::size_t> variant;
    if (!choice.empty()) {
        variant = pick(names, choice);
        if (!variant) ctx.fail(no_such_item("variant", choice, names));
    }
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            tinygltf::Primitive& prim = model.meshes[m].primitives[p];
            const std::string who = mesh_name(model, int(m)) + " primitive " + std::to_string(p);
            if (const auto material = mapped_material(ctx, prim, names.size(), variant, who))
                prim.material = *material;
        }
}

}  // namespace glint::gltf
