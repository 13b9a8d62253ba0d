#include "frame/frame_region.h"

#include <charconv>

#include "base/error.h"
#include "frame/frame_tiling.h"

namespace glint {
namespace {

/// Parses exactly `count` non-negative integers separated by `separator`.
template <std::size_t count>
bool parse_ints(const std::string& text, char separator, int (&out)[count]) {
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0) {
            if (p == end || *p != separator) return false;
            ++p;
        }
        auto [next, ec] = std::from_chars(p, end, out[i]);
        if (ec != std::errc() || next == p || out[i] < 0) return false;
        p = next;
    }
    return p == end;
}

std::string size_text(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

std::optional<PixelWindow> parse_region(const std::string& text) {
    int v[4];
    if (!parse_ints(text, ',', v) || v[0] >= v[2] || v[1] >= v[3]) return std::nullopt;
    return PixelWindow{v[0], v[1], v[2], v[3]};
}

std::optional<TileChoice> parse_tile(const std::string& text) {
    int v[2];
    if (!parse_ints(text, '/', v) || v[0] >= v[1] || v[1] > max_tiles) return std::nullopt;
    return TileChoice{v[0], v[1]};
}

PixelWindow render_window(const std::optional<PixelWindow>& region,
                          const std::optional<TileChoice>& tile, int width, int height) {
    const PixelWindow frame{0, 0, width, height};
    if (region) {
        if (!frame.contains(*region))
            throw UsageError("--region " + to_string(*region) + " reaches outside the " +
                             size_text(width, height) + " frame (x1 <= " + std::to_string(width) +
                             " and y1 <= " + std::to_string(height) + " are needed)");
        return *region;
    }
    if (tile) {
        const std::optional<TileGrid> grid = tile_grid(width, height, tile->count);
        if (!grid)
            throw UsageError("--tile " + std::to_string(tile->index) + "/" +
                             std::to_string(tile->count) + ": a " + size_text(width, height) +
                             " frame cannot be cut into " + std::to_string(tile->count) + " tiles");
        return tile_window(width, height, *grid, tile->index);
    }
    return frame;
}

}  // namespace glint
