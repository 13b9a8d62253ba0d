#pragma once

// Internal to the glTF loader: KHR_animation_pointer, animation channels that target any
// animatable property of the file by a JSON pointer ("/materials/0/emissiveFactor").

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scene/gltf_context.h"

namespace glint::gltf {

struct PointerProperty;

/// A property a pointer names, resolved against the file: which object, and the path below it.
struct PointerTarget {
    enum class Kind { node, mesh, material, camera, light };
    Kind kind = Kind::node;
    std::size_t index = 0;
    std::vector<std::string>
        path;  ///< Below the object: {"pbrMetallicRoughness", "metallicFactor"}.
    /// Values per key: fixed by the property (3 for a colour, 1 for a factor), or the output
    /// accessor's component count for an extension's property glint has no table for.
    std::size_t width = 0;
    /// The table entry of a property at a fixed place; null for a material extension's
    /// property or a texture transform, written by their path.
    const PointerProperty* property = nullptr;

    bool animates_materials() const { return kind == Kind::material; }
};

/// Resolves `pointer`; nullopt, with `why` set, for a property glint does not animate or an
/// object the file does not have. `output_components` is the sampler output's component count,
/// used where the property does not fix it.
std::optional<PointerTarget> resolve_pointer(const tinygltf::Model& model,
                                             const std::string& pointer,
                                             std::size_t output_components, std::string& why);

/// Writes one sampled value into the model, where the loader then reads it (node transforms,
/// morph weights, material factors and texture transforms, camera lenses, lights).
void write_pointer(tinygltf::Model& model, const PointerTarget& target,
                   const std::vector<double>& value);

/// tinygltf 2.8 drops a channel whose target has no `node`, which KHR_animation_pointer's do
/// not have: gives each such channel the node -1, which the animation reader then ignores.
/// Returns whether the document changed.
bool keep_pointer_channels(nlohmann::json& doc);

}  // namespace glint::gltf
