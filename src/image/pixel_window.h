#pragma once

#include <algorithm>
#include <cstddef>
#include <string>

namespace glint {

/// A rectangle of pixels [x0, x1) x [y0, y1) in frame coordinates (row 0 at the top).
struct PixelWindow {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    std::size_t pixels() const {
        return empty() ? 0 : std::size_t(width()) * std::size_t(height());
    }
    bool contains(const PixelWindow& o) const {
        return o.x0 >= x0 && o.y0 >= y0 && o.x1 <= x1 && o.y1 <= y1;
    }
    bool operator==(const PixelWindow&) const = default;
};

/// The pixels in both a and b (empty when they are disjoint).
inline PixelWindow intersection(const PixelWindow& a, const PixelWindow& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

/// "X0,Y0,X1,Y1", the syntax of `glint render --region`.
inline std::string to_string(const PixelWindow& w) {
    return std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," +
           std::to_string(w.y1);
}

}  // namespace glint
