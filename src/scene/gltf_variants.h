#pragma once

// Internal to the glTF loader: KHR_materials_variants, one variant chosen at load time.

#include <string>
#include <vector>

#include "scene/gltf_context.h"

namespace glint::gltf {

/// The names of the variants the file declares, in order ("" for an unnamed one).
std::vector<std::string> variant_names(const Context& ctx);

/// Checks every primitive's variant mappings (Error for one naming a material or variant that
/// does not exist) and, when `choice` (a name or an index; empty = none) picks a variant, gives
/// each primitive the material of its first mapping that lists it (glTF's own otherwise).
/// Throws UsageError, listing the variants there are, when `choice` picks none.
void apply_variant(const Context& ctx, const std::vector<std::string>& names,
                   const std::string& choice, tinygltf::Model& model);

}  // namespace glint::gltf
