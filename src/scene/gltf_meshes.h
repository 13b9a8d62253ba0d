#pragma once

// Internal to the glTF loader: a mesh's triangle primitives decoded into local space.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "scene/gltf_context.h"
#include "scene/gltf_morph_targets.h"
#include "scene/gltf_skins.h"
#include "scene/scene.h"

namespace glint::gltf {

/// One triangle primitive in the mesh's own space, as triangle list. When the file has no
/// normals, has_normals is false and every triangle has its own three vertices, so that flat
/// normals can be computed per face after the instance transform.
struct PrimitiveData {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec4> tangents;  ///< TANGENT or generated; empty = none (see Scene).
    std::vector<glm::vec2> texcoords0, texcoords1;
    std::vector<glm::vec4> colors;
    std::vector<glm::uvec3> triangles;
    std::vector<MorphTarget> targets;  ///< Displacements per vertex, in mesh space.
    SkinInfluences influences;         ///< per_vertex == 0 when not skinned.
    /// Per vertex, once posed by a skin: whether its skin matrix mirrors. Empty otherwise.
    std::vector<uint8_t> mirrored;
    int material = -1;
    std::size_t primitive = 0;  ///< Its index in the glTF mesh, for messages.
    bool has_normals = false;
};

/// Decodes every triangle primitive of mesh `index`, with its morph targets and skin
/// influences (weights that do not sum to 1 are normalized, with one warning for the mesh);
/// points and lines are skipped with a warning, as are triangles with non-finite corners.
/// `materials` (the loaded ones, default last) tell which primitives need tangents for a normal
/// map. Throws on malformed data.
std::vector<PrimitiveData> decode_mesh(const Context& ctx, int index,
                                       const std::vector<Material>& materials);

}  // namespace glint::gltf
