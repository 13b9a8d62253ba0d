#include "frame/frame_tiling.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace glint {
namespace {

/// The i-th of k+1 boundaries cutting n into k runs whose lengths differ by at most one.
int split(int i, int n, int k) {
    return int((long long)i * n / k);
}

/// "x=X0..X1-1, y=Y": a run of pixels in one row, both ends included.
std::string pixels_text(int x0, int x1, int y) {
    const std::string xs =
        x1 - x0 == 1 ? std::to_string(x0) : std::to_string(x0) + ".." + std::to_string(x1 - 1);
    return "x=" + xs + ", y=" + std::to_string(y);
}

}  // namespace

std::optional<TileGrid> tile_grid(int width, int height, int count) {
    std::optional<TileGrid> best;
    double best_cost = 0.0;
    for (int columns = 1; columns <= count && columns <= width; ++columns) {
        if (count % columns) continue;
        const int rows = count / columns;
        if (rows > height) continue;
        // How far the cell's aspect ratio is from 1, symmetric in wide and tall.
        const double cost = std::abs(std::log(double(width) * rows / (double(height) * columns)));
        if (!best || cost < best_cost) best = TileGrid{columns, rows}, best_cost = cost;
    }
    return best;
}

PixelWindow tile_window(int width, int height, TileGrid grid, int index) {
    const int column = index % grid.columns, row = index / grid.columns;
    return {split(column, width, grid.columns), split(row, height, grid.rows),
            split(column + 1, width, grid.columns), split(row + 1, height, grid.rows)};
}

std::optional<std::string> tiling_problem(const PixelWindow& frame,
                                          std::span<const PixelWindow> parts,
                                          std::span<const std::string> names) {
    std::size_t covered = 0;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].empty() || !frame.contains(parts[i]))
            return names[i] + ": data window " + to_string(parts[i]) + " lies outside the " +
                   std::to_string(frame.width()) + "x" + std::to_string(frame.height()) + " frame";
        covered += parts[i].pixels();
    }
    for (std::size_t i = 0; i < parts.size(); ++i)
        for (std::size_t j = i + 1; j < parts.size(); ++j) {
            const PixelWindow both = intersection(parts[i], parts[j]);
            if (!both.empty())
                return names[i] + " and " + names[j] + " overlap in pixels " + to_string(both);
        }
    if (covered == frame.pixels()) return std::nullopt;

    // Without overlaps, fewer covered pixels than the frame has means a gap. The first
    // uncovered pixel, row by row, lies on the frame's top row or right below some part (the
    // pixel above it is covered by a part that ends there), so only those rows need a sweep.
    std::set<int> rows{frame.y0};
    for (const PixelWindow& p : parts)
        if (p.y1 < frame.y1) rows.insert(p.y1);
    for (const int y : rows) {
        std::vector<std::pair<int, int>> spans;
        for (const PixelWindow& p : parts)
            if (p.y0 <= y && y < p.y1) spans.emplace_back(p.x0, p.x1);
        std::sort(spans.begin(), spans.end());
        int x = frame.x0;
        for (const auto& [x0, x1] : spans) {
            if (x0 > x) break;
            x = std::max(x, x1);
        }
        if (x < frame.x1) {
            int end = frame.x1;
            for (const auto& [x0, x1] : spans)
                if (x0 >= x) end = std::min(end, x0);
            return "gap: no part covers pixels " + pixels_text(x, end, y);
        }
    }
    return "gap: the parts cover " + std::to_string(covered) + " of the frame's " +
           std::to_string(frame.pixels()) + " pixels";
}

}  // namespace glint
