#pragma once

#include <optional>
#include <string>

#include "image/pixel_window.h"

namespace glint {

/// `glint render --tile I/N`: the index-th (0-based) of count tiles of the frame.
struct TileChoice {
    int index = 0, count = 1;
    bool operator==(const TileChoice&) const = default;
};

/// The largest N of `--tile I/N`.
constexpr int max_tiles = 1 << 16;

/// Parses `--region X0,Y0,X1,Y1`: non-negative integers with x0 < x1 and y0 < y1 (the frame is
/// checked later, once its size is known). Empty when malformed.
std::optional<PixelWindow> parse_region(const std::string& text);

/// Parses `--tile I/N`: 0 <= I < N <= max_tiles. Empty when malformed.
std::optional<TileChoice> parse_tile(const std::string& text);

/// The pixels of a width x height frame that a render asks for: its --region, its --tile (see
/// tile_grid) or, with neither, the whole frame. Throws UsageError when the region reaches
/// outside the frame or the frame cannot be cut into that many tiles.
PixelWindow render_window(const std::optional<PixelWindow>& region,
                          const std::optional<TileChoice>& tile, int width, int height);

}  // namespace glint
