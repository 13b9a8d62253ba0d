#pragma once

#include <optional>
#include <span>
#include <string>

#include "image/pixel_window.h"

namespace glint {

/// Columns x rows of the grid that `glint render --tile I/N` cuts a frame into.
struct TileGrid {
    int columns = 1, rows = 1;
};

/// The grid of `count` tiles for a width x height frame: of the factorisations columns x rows =
/// count that fit (columns <= width, rows <= height), the one whose cells are closest to square
/// (ties: fewer columns). Empty when count cannot be laid out (e.g. a prime above both sizes).
std::optional<TileGrid> tile_grid(int width, int height, int count);

/// Tile `index` (0-based, row by row, left to right) of `grid` over a width x height frame.
/// Column widths differ by at most one pixel, and so do row heights, so the tiles' pixel counts
/// differ by at most one row plus one column.
PixelWindow tile_window(int width, int height, TileGrid grid, int index);

/// Why `parts` (named by `names`, same length) do not tile `frame` exactly, each pixel in one
/// part: a part outside the frame, two parts that overlap, or the first pixel (row by row) that
/// no part covers. Empty when they tile it.
std::optional<std::string> tiling_problem(const PixelWindow& frame,
                                          std::span<const PixelWindow> parts,
                                          std::span<const std::string> names);

}  // namespace glint
