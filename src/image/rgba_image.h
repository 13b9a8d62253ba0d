#pragma once

#include <glm/vec4.hpp>
#include <vector>

namespace glint {

/// A decoded image as linear float RGBA, row 0 at the top.
struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels;

    const glm::vec4& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

}  // namespace glint
