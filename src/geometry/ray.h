#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>

#include "geometry/instance.h"

namespace glint {

/// The triangle index of no triangle.
inline constexpr uint32_t no_prim = ~0u;

/// A ray segment: the points origin + t * dir for t in [t_min, t_max].
struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 dir{0.0f, 0.0f, -1.0f};
    float t_min = 0.0f;
    float t_max = std::numeric_limits<float>::infinity();
    /// The triangle the ray leaves (a triangle index of an instance, as in Hit), which glint's
    /// accelerators skip. A ray leaving a flat triangle cannot meet it again, and a ray offset
    /// off it still passes through its edges at t near 0, so skipping it saves the exact test of
    /// half the triangles that bounce and shadow rays find inside their edges.
    uint32_t skip_prim = no_prim;
    uint32_t skip_instance = no_instance;
};

}  // namespace glint
