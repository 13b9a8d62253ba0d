#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "image/rgba_image.h"

namespace glint {

/// glTF sampler wrap modes.
enum class Wrap { repeat, clamp_to_edge, mirrored_repeat };

/// Texel filter; glTF's mipmap minification modes fall back to their base filter for now.
enum class Filter { nearest, linear };

/// How a texture is looked up, from the glTF sampler.
struct TextureSampler {
    Wrap wrap_s = Wrap::repeat;
    Wrap wrap_t = Wrap::repeat;
    Filter mag_filter = Filter::linear;
    Filter min_filter = Filter::linear;
};

/// An image (index into Scene::images) with its sampler.
struct Texture {
    uint32_t image = 0;
    TextureSampler sampler;
};

/// Looks up an image at glTF texture coordinates: (0, 0) is the top-left corner of the first
/// texel row, texel centres sit at half-integers. The magnification filter is used throughout,
/// since without ray footprints a lookup cannot tell minification from magnification.
glm::vec4 sample_texture(const RgbaImage& image, const TextureSampler& sampler, glm::vec2 uv);

}  // namespace glint
