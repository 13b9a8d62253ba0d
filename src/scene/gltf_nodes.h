#pragma once

// Internal to the glTF loader: node transforms, local and world.

#include <glm/mat4x4.hpp>
#include <vector>

#include "scene/gltf_context.h"

namespace glint::gltf {

/// The node's local transform: its matrix, or T * R * S.
glm::mat4 local_transform(const tinygltf::Node& node);

/// The world transform of every node of the file, each its parents' product with its own, for
/// nodes inside the rendered scene or not: skin joints are nodes wherever they are. Throws the
/// one-line "<file>: node N ..." error on a child that does not exist or a cycle.
std::vector<glm::mat4> world_transforms(const Context& ctx);

}  // namespace glint::gltf
