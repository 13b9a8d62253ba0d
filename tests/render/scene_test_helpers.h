#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "scene/scene.h"

namespace glint {

/// Completes a scene built in a test from positions, normals, triangles and materials: zero
/// UVs, white vertex colours and its bounds, as the loader would give a file without them.
inline void finish_test_scene(Scene& s) {
    s.texcoords0.assign(s.positions.size(), glm::vec2(0));
    s.texcoords1 = s.texcoords0;
    s.colors.assign(s.positions.size(), glm::vec4(1));
    for (const glm::vec3& p : s.positions) s.bounds.extend(p);
}

}  // namespace glint
