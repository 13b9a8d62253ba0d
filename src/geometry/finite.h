#pragma once

#include <cmath>
#include <glm/vec3.hpp>

namespace glint {

/// Whether every component is finite: neither NaN nor infinite.
inline bool is_finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace glint
