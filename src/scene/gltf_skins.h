#pragma once

// Internal to the glTF loader: skins, the joints' influences decoded once per mesh and the
// joint matrices applied per node.

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "scene/gltf_context.h"

namespace glint::gltf {

/// Every weight set of a primitive (JOINTS_n with WEIGHTS_n), flattened: vertex v's k-th
/// influence is joints[v * per_vertex + k] with weights[...], k running over the sets' four
/// components in set order. per_vertex == 0: the primitive is not skinned.
struct SkinInfluences {
    std::size_t per_vertex = 0;
    std::vector<uint32_t> joints;
    std::vector<float> weights;
};

/// The influences of `prim`, each set's accessors holding `vertices` values (else the one-line
/// "<file>: <who>: WEIGHTS_0 has ... values" error). Each vertex's weights are scaled to sum
/// to 1; `unnormalized` counts the vertices whose sum was off by more than the weights' type
/// can round (a vertex whose weights are all 0 keeps them: it stays where the mesh puts it).
SkinInfluences read_skin_influences(const Context& ctx, const tinygltf::Primitive& prim,
                                    std::size_t vertices, const std::string& who,
                                    std::size_t& unnormalized);

/// Skin `skin`'s joint matrices: each joint's world transform (from `worlds`, every node's)
/// times its inverse bind matrix (identity without inverseBindMatrices). Throws on a joint that
/// is not a node or an inverseBindMatrices count that is not the joint count.
std::vector<glm::mat4> joint_matrices(const Context& ctx, int skin,
                                      const std::vector<glm::mat4>& worlds);

/// Moves positions, normals and tangents from mesh space to world space by each vertex's blend
/// of joint matrices (normals by its inverse transpose). `mirrored` receives, per vertex,
/// whether that blend mirrors (then the tangent's w is flipped here). A joint index past the
/// skin's list, with a non-zero weight, is the "<file>: <who>: ..." error.
void apply_skin(const Context& ctx, const SkinInfluences& influences,
                const std::vector<glm::mat4>& joints, int skin, const std::string& who,
                std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals,
                std::vector<glm::vec4>& tangents, std::vector<uint8_t>& mirrored);

}  // namespace glint::gltf
