#pragma once

// Internal to the glTF loader: EXT_mesh_gpu_instancing, one mesh drawn at many transforms.

#include <glm/mat4x4.hpp>
#include <optional>
#include <vector>

#include "scene/gltf_context.h"

namespace glint::gltf {

/// The node's EXT_mesh_gpu_instancing transforms, T * R * S from its TRANSLATION, ROTATION and
/// SCALE accessors (each optional, all of one count), in the node's local space: the mesh is
/// drawn once per transform, at world * transform, and not at world alone. nullopt when the
/// node does not use the extension. Instances with a NaN or infinite translation or scale are
/// left out, with one warning. Throws the one-line "<file>: node N: ..." error otherwise.
std::optional<std::vector<glm::mat4>> instance_transforms(const Context& ctx, int node);

}  // namespace glint::gltf
