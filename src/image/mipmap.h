#pragma once

#include <vector>

#include "image/rgba_image.h"

namespace glint {

/// The mipmap levels below `level0`: level i + 1 is level i shrunk to half its size in each
/// dimension (rounded down, at least 1), by OpenImageIO's area-averaging box filter, down to
/// 1x1. Empty for an empty or 1x1 image. Their pixels add up to at most a third of level 0's.
/// Edges are clamped while filtering, whatever the sampler's wrap mode.
std::vector<RgbaImage> mip_levels(const RgbaImage& level0);

}  // namespace glint
