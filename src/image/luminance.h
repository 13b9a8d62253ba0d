#pragma once

#include <glm/vec3.hpp>

namespace glint {

/// Relative luminance of linear Rec.709 / sRGB primaries (ITU-R BT.709 Y weights).
inline float luminance(const glm::vec3& c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

}  // namespace glint
