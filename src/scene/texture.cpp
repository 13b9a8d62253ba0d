#include "scene/texture.h"

#include <cmath>
#include <glm/common.hpp>

namespace glint {
namespace {

/// Maps an integer texel coordinate into [0, size) according to the wrap mode.
int wrap_index(int i, int size, Wrap wrap) {
    switch (wrap) {
        case Wrap::clamp_to_edge:
            return i < 0 ? 0 : (i >= size ? size - 1 : i);
        case Wrap::mirrored_repeat: {
            const int period = 2 * size;
            int m = i % period;
            if (m < 0) m += period;
            return m < size ? m : period - 1 - m;
        }
        case Wrap::repeat:
        default: {
            int m = i % size;
            return m < 0 ? m + size : m;
        }
    }
}

/// A float texel coordinate as an int, with NaN and huge values kept in range before the cast.
int floor_to_int(float x) {
    constexpr float limit = 1 << 30;
    if (!(x > -limit)) return 0;
    if (x > limit) return int(limit);
    return int(std::floor(x));
}

}  // namespace

glm::vec4 sample_texture(const RgbaImage& image, const TextureSampler& sampler, glm::vec2 uv) {
    if (image.width <= 0 || image.height <= 0) return glm::vec4(1.0f);
    const float x = uv.x * float(image.width) - 0.5f;
    const float y = uv.y * float(image.height) - 0.5f;
    auto texel = [&](int ix, int iy) {
        return image.at(wrap_index(ix, image.width, sampler.wrap_s),
                        wrap_index(iy, image.height, sampler.wrap_t));
    };
    if (sampler.mag_filter == Filter::nearest)
        return texel(floor_to_int(x + 0.5f), floor_to_int(y + 0.5f));
    const int x0 = floor_to_int(x), y0 = floor_to_int(y);
    const float fx = std::isfinite(x) ? x - std::floor(x) : 0.0f;
    const float fy = std::isfinite(y) ? y - std::floor(y) : 0.0f;
    const glm::vec4 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx);
    const glm::vec4 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx);
    return glm::mix(top, bottom, fy);
}

}  // namespace glint
