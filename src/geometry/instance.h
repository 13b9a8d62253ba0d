#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>

namespace glint {

/// One placed copy of a mesh that is stored once (EXT_mesh_gpu_instancing): which mesh, and
/// the affine map from its space to the world.
struct Instance {
    uint32_t mesh = 0;
    glm::mat4 to_world{1.0f};
};

/// The instance of a hit on the scene's own world-space triangles, which no instance places.
inline constexpr uint32_t no_instance = ~0u;

}  // namespace glint
