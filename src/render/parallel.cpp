#include "render/parallel.h"

#include <algorithm>

namespace glint {

void parallel_for_tiles(int width, int height, int tile_size, int threads,
                        const std::function<void(const Tile&)>& body, std::stop_token stop) {
    const int tiles_x = (width + tile_size - 1) / tile_size;
    const int tiles_y = (height + tile_size - 1) / tile_size;
    parallel_for_index(
        tiles_x * tiles_y, threads,
        [&](int i) {
            const int x0 = (i % tiles_x) * tile_size, y0 = (i / tiles_x) * tile_size;
            body(Tile{x0, y0, std::min(x0 + tile_size, width), std::min(y0 + tile_size, height)});
        },
        stop);
}

}  // namespace glint
