#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "geometry/triangle.h"
#include "image/rgba_image.h"

namespace glint {

/// glTF sampler wrap modes.
enum class Wrap { repeat, clamp_to_edge, mirrored_repeat };

/// Texel filter within one mipmap level.
enum class Filter { nearest, linear };

/// How minification uses the mipmap pyramid: glTF's NEAREST / LINEAR minFilters read level 0
/// only (none); *_MIPMAP_NEAREST take the nearest level, *_MIPMAP_LINEAR blend the two nearest.
enum class MipFilter { none, nearest, linear };

/// How a texture is looked up, from the glTF sampler. A sampler without minFilter gets
/// trilinear filtering (linear texels, linear between levels), which glTF leaves to the viewer.
struct TextureSampler {
    Wrap wrap_s = Wrap::repeat;
    Wrap wrap_t = Wrap::repeat;
    Filter mag_filter = Filter::linear;
    Filter min_filter = Filter::linear;
    MipFilter mip_filter = MipFilter::linear;
};

/// An image (index into Scene::images and Scene::mip_levels) with its sampler.
struct Texture {
    uint32_t image = 0;
    TextureSampler sampler;
};

/// Looks up level 0 of an image at glTF texture coordinates with the magnification filter:
/// (0, 0) is the top-left corner of the first texel row, texel centres sit at half-integers.
glm::vec4 sample_texture(const RgbaImage& image, const TextureSampler& sampler, glm::vec2 uv);

/// Looks up a mipmapped image at level of detail `lod` (0 = level 0, 1 = level 1, ...;
/// `coarser` holds levels 1, 2, ...). lod <= 0 magnifies (magFilter on level 0); above 0 the
/// minFilter and its mipmap mode decide, and lod is clamped to the coarsest level.
glm::vec4 sample_texture(const RgbaImage& level0, const std::vector<RgbaImage>& coarser,
                         const TextureSampler& sampler, glm::vec2 uv, float lod);

/// The ray-cone level of detail (Akenine-Moeller et al. 2019, "Texture Level of Detail
/// Strategies for Real-Time Ray Tracing"): log2 of the footprint's width in texels, from the
/// footprint's world-space width, the triangle's UV units per world unit (uv_density) and the
/// texture transform's scale. -inf (level 0) when any factor is 0.
float texture_lod(float footprint, float uv_density, float uv_scale, const RgbaImage& level0);

/// sqrt(UV area / world area) of a triangle: UV units per world unit, isotropic. 0 when the
/// triangle or its UVs are degenerate.
float uv_density(const Triangle& t, glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2);

}  // namespace glint
