#include "scene/texture.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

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

/// One level, nearest or bilinear, with the sampler's wrap modes.
glm::vec4 sample_level(const RgbaImage& image, const TextureSampler& sampler, Filter filter,
                       glm::vec2 uv) {
    if (image.width <= 0 || image.height <= 0) return glm::vec4(1.0f);
    const float x = uv.x * float(image.width) - 0.5f;
    const float y = uv.y * float(image.height) - 0.5f;
    auto texel = [&](int ix, int iy) {
        return image.at(wrap_index(ix, image.width, sampler.wrap_s),
                        wrap_index(iy, image.height, sampler.wrap_t));
    };
    if (filter == Filter::nearest) return texel(floor_to_int(x + 0.5f), floor_to_int(y + 0.5f));
    const int x0 = floor_to_int(x), y0 = floor_to_int(y);
    const float fx = std::isfinite(x) ? x - std::floor(x) : 0.0f;
    const float fy = std::isfinite(y) ? y - std::floor(y) : 0.0f;
    const glm::vec4 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), fx);
    const glm::vec4 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), fx);
    return glm::mix(top, bottom, fy);
}

}  // namespace

glm::vec4 sample_texture(const RgbaImage& image, const TextureSampler& sampler, glm::vec2 uv) {
    return sample_level(image, sampler, sampler.mag_filter, uv);
}

glm::vec4 sample_texture(const RgbaImage& level0, const std::vector<RgbaImage>& coarser,
                         const TextureSampler& sampler, glm::vec2 uv, float lod) {
    if (!(lod > 0.0f)) return sample_level(level0, sampler, sampler.mag_filter, uv);
    const Filter filter = sampler.min_filter;
    if (sampler.mip_filter == MipFilter::none || coarser.empty())
        return sample_level(level0, sampler, filter, uv);
    const float top = float(coarser.size());
    lod = std::min(lod, top);
    auto level = [&](int i) -> const RgbaImage& { return i == 0 ? level0 : coarser[i - 1]; };
    if (sampler.mip_filter == MipFilter::nearest)
        return sample_level(level(int(std::lround(lod))), sampler, filter, uv);
    const int lo = int(std::floor(lod));
    const float f = lod - float(lo);
    const glm::vec4 a = sample_level(level(lo), sampler, filter, uv);
    if (f == 0.0f || lo >= int(top)) return a;
    return glm::mix(a, sample_level(level(lo + 1), sampler, filter, uv), f);
}

float texture_lod(float footprint, float uv_density, float uv_scale, const RgbaImage& level0) {
    const float texels_per_world =
        uv_density * uv_scale * std::sqrt(float(level0.width) * float(level0.height));
    const float width = footprint * texels_per_world;
    // NaN and 0 both give level 0.
    return width > 0.0f ? std::log2(width) : -std::numeric_limits<float>::infinity();
}

float uv_density(const Triangle& t, glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2) {
    const float world = glm::length(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
    const glm::vec2 d1 = uv1 - uv0, d2 = uv2 - uv0;
    const float uv = std::abs(d1.x * d2.y - d2.x * d1.y);
    const float ratio = uv / world;
    return ratio > 0.0f && std::isfinite(ratio) ? std::sqrt(ratio) : 0.0f;
}

}  // namespace glint
