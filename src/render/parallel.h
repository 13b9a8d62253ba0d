#pragma once

#include <functional>
#include <stop_token>

#include "base/parallel_for.h"
#include "image/pixel_window.h"

namespace glint {

/// A rectangle of pixels [x0, x1) x [y0, y1).
using Tile = PixelWindow;

/// Runs body(tile) for every tile of a width x height image on `threads` worker threads
/// (threads <= 1 runs inline, for debugging). Tiles are handed out in a fixed order from a
/// shared counter; each is processed by one thread, sequentially inside. The first exception a
/// body throws is rethrown here after all workers have stopped; the rest of the tiles are
/// skipped. A stop request skips the remaining tiles too; tiles already started finish.
void parallel_for_tiles(int width, int height, int tile_size, int threads,
                        const std::function<void(const Tile&)>& body, std::stop_token stop = {});

}  // namespace glint
