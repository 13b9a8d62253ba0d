#pragma once

#include <vector>

#include "image/rgba_image.h"

namespace glint {

/// The mipmap levels below `level0`: level i + 1 is level i shrunk to half its size in each
/// dimension (rounded down), by OpenImageIO's area-averaging box filter, until the shorter side
/// is one texel (1x1 for a square power of two). Stopping there, rather than halving the longer
/// side on alone, keeps every level at most a quarter of the one above, so that the levels add
/// up to at most a third of level 0; an image one texel high or wide has none. Edges are
/// clamped while filtering, whatever the sampler's wrap mode.
std::vector<RgbaImage> mip_levels(const RgbaImage& level0);

}  // namespace glint
