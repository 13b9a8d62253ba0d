#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace glint {

/// Per-vertex tangents for a normal map read through `uvs`, in glTF's convention: xyz is the
/// unit direction of increasing u, orthogonal to the vertex normal, and w = +-1 makes
/// cross(normal, xyz) * w the direction of *decreasing* v (glTF's v runs down the image, the
/// normal map's +Y up it).
///
/// Like MikkTSpace in spirit: each triangle's UV-derivative tangent and bitangent are projected
/// onto every corner's normal plane, normalised and accumulated weighted by the corner angle;
/// the sum is Gram-Schmidt-orthogonalised against the normal and the handedness follows the
/// accumulated bitangent. Unlike MikkTSpace, vertices are never split where neighbouring
/// triangles disagree on handedness (the sums are just averaged), and degenerate UV triangles
/// contribute nothing. Vertices that get no usable tangent are (0, 0, 0, 1).
///
/// `normals` may be empty: each triangle's face normal is used then (the caller gives every
/// triangle its own vertices in that case).
std::vector<glm::vec4> generate_tangents(const std::vector<glm::vec3>& positions,
                                         const std::vector<glm::vec3>& normals,
                                         const std::vector<glm::vec2>& uvs,
                                         const std::vector<glm::uvec3>& triangles);

}  // namespace glint
