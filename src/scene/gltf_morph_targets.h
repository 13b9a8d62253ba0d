#pragma once

// Internal to the glTF loader: morph targets, decoded once per mesh and weighted per node.

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "scene/gltf_context.h"

namespace glint::gltf {

/// One morph target of a primitive: per-vertex displacements, each empty when the target does
/// not move that attribute (or the primitive has none to move).
struct MorphTarget {
    std::vector<glm::vec3> positions, normals, tangents;
};

/// The morph targets of `prim` (POSITION, NORMAL and TANGENT; sparse and normalized accessors
/// as read_floats reads them). NORMAL deltas are read only when the primitive has normals, and
/// TANGENT deltas only when it has tangents of its own. Each must have `vertices` values, else
/// the one-line "<file>: <who>: morph target T: POSITION has ... values" error is thrown.
std::vector<MorphTarget> read_morph_targets(const Context& ctx, const tinygltf::Primitive& prim,
                                            std::size_t vertices, bool has_normals,
                                            bool has_tangents, const std::string& who);

/// The weights of the mesh of node `node`: the node's own, else the mesh's, else none (all 0).
/// A list whose length is not `targets` is the "<file>: node N: ..." error.
std::vector<float> morph_weights(const Context& ctx, int node, std::size_t targets);

/// Adds the weighted displacements to the rest pose, in mesh space; normals and tangents are
/// re-normalized after (their w kept). Weights of 0 cost nothing.
void apply_morph(const std::vector<MorphTarget>& targets, const std::vector<float>& weights,
                 std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals,
                 std::vector<glm::vec4>& tangents);

}  // namespace glint::gltf
