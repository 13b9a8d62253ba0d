#include "scene/gltf_attribute_types.h"

#include <algorithm>
#include <string_view>

namespace glint::gltf {
namespace {

/// A componentType and its normalized flag.
struct Encoding {
    int component_type;
    bool normalized;
};

constexpr Encoding f32{TINYGLTF_COMPONENT_TYPE_FLOAT, false};
constexpr Encoding i8{TINYGLTF_COMPONENT_TYPE_BYTE, false};
constexpr Encoding i8n{TINYGLTF_COMPONENT_TYPE_BYTE, true};
constexpr Encoding u8{TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, false};
constexpr Encoding u8n{TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, true};
constexpr Encoding i16{TINYGLTF_COMPONENT_TYPE_SHORT, false};
constexpr Encoding i16n{TINYGLTF_COMPONENT_TYPE_SHORT, true};
constexpr Encoding u16{TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, false};
constexpr Encoding u16n{TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, true};

/// The encodings one attribute semantic may have: core glTF's (§3.7.2.1) and those
/// KHR_mesh_quantization adds.
struct Rule {
    std::string_view semantic;
    bool indexed;  ///< TEXCOORD_0, TEXCOORD_1, ... rather than the bare name.
    std::vector<Encoding> core, quantized;
};

// The attributes glint reads, but JOINTS_n and WEIGHTS_n: read_skin_influences checks those.
const std::vector<Rule> rules = {
    {"POSITION", false, {f32}, {i8, i8n, u8, u8n, i16, i16n, u16, u16n}},
    {"NORMAL", false, {f32}, {i8n, i16n}},
    {"TANGENT", false, {f32}, {i8n, i16n}},
    {"TEXCOORD", true, {f32, u8n, u16n}, {i8, i8n, u8, i16, i16n, u16}},
    {"COLOR", true, {f32, u8n, u16n}, {}},
};

const Rule* rule_for(std::string_view attribute) {
    for (const Rule& r : rules) {
        if (!r.indexed && attribute == r.semantic) return &r;
        const std::string_view n = attribute.substr(std::min(attribute.size(), r.semantic.size()));
        if (r.indexed && attribute.starts_with(r.semantic) && n.size() > 1 && n[0] == '_' &&
            std::all_of(n.begin() + 1, n.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return &r;
    }
    return nullptr;
}

/// Whether the accessor has encoding `e`. A float's normalized flag is ignored: glTF forbids
/// it, but it cannot change what the floats mean.
bool has(const tinygltf::Accessor& acc, Encoding e) {
    return acc.componentType == e.component_type &&
           (e.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT || acc.normalized == e.normalized);
}

bool has_any(const tinygltf::Accessor& acc, const std::vector<Encoding>& encodings) {
    return std::any_of(encodings.begin(), encodings.end(), [&](Encoding e) { return has(acc, e); });
}

std::string name_of(Encoding e) {
    std::string base;
    switch (e.component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return "float";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE:
            return "double";
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            base = "byte";
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            base = "unsigned byte";
            break;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            base = "short";
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            base = "unsigned short";
            break;
        case TINYGLTF_COMPONENT_TYPE_INT:
            base = "int";
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            base = "unsigned int";
            break;
        default:
            base = "componentType " + std::to_string(e.component_type);
    }
    return e.normalized ? "normalized " + base : base;
}

/// "a, b or c".
std::string listed(const std::vector<Encoding>& encodings) {
    std::string out;
    for (std::size_t i = 0; i < encodings.size(); ++i)
        out += (i == 0 ? "" : i + 1 == encodings.size() ? " or " : ", ") + name_of(encodings[i]);
    return out;
}

std::string allowed(const Rule& r) {
    return listed(r.core) +
           (r.quantized.empty() ? "" : ", or with KHR_mesh_quantization " + listed(r.quantized));
}

bool declares_quantization(const tinygltf::Model& model) {
    for (const auto* list : {&model.extensionsUsed, &model.extensionsRequired})
        if (std::find(list->begin(), list->end(), "KHR_mesh_quantization") != list->end())
            return true;
    return false;
}

}  // namespace

void check_attribute_types(const Context& ctx) {
    const tinygltf::Model& model = ctx.model;
    const bool declared = declares_quantization(model);
    std::string first_undeclared;
    std::size_t undeclared = 0;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const auto& primitives = model.meshes[m].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            for (const auto& [attribute, index] : primitives[p].attributes) {
                const Rule* rule = rule_for(attribute);
                // A missing accessor is reported by whoever reads it.
                if (!rule || index < 0 || std::size_t(index) >= model.accessors.size()) continue;
                const tinygltf::Accessor& acc = model.accessors[index];
                if (has_any(acc, rule->core)) continue;
                const std::string what = mesh_name(model, int(m)) + " primitive " +
                                         std::to_string(p) + ": " + attribute + " (accessor " +
                                         std::to_string(index) + ") is " +
                                         name_of({acc.componentType, acc.normalized});
                if (!has_any(acc, rule->quantized))
                    ctx.fail(what + ", which glTF does not allow; " + attribute + " may be " +
                             allowed(*rule));
                if (!declared && undeclared++ == 0) first_undeclared = what;
            }
        }
    }
    // A writer that forgot to declare the extension: invalid glTF, but the data can mean only
    // one thing, so it is read. Said once, not once per primitive of a large file.
    if (undeclared)
        ctx.warn(first_undeclared +
                 ", which glTF allows only with KHR_mesh_quantization, and the file does not "
                 "declare it in extensionsUsed; read as that extension defines" +
                 (undeclared == 1 ? ""
                  : undeclared == 2
                      ? " (and 1 more attribute like it)"
                      : " (and " + std::to_string(undeclared - 1) + " more attributes like it)"));
}

}  // namespace glint::gltf
