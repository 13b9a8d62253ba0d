#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

namespace glint {

/// An n x n table of a function over [0, 1]^2, sampled at x, y = i / (n - 1) and read back
/// with bilinear interpolation (arguments clamped to the square): the form of every
/// precomputed directional-albedo table, indexed by cos(theta) and a roughness.
template <int n>
struct LookupTable2D {
    static_assert(n >= 2);
    std::array<float, std::size_t(n* n)> values{};

    /// The grid coordinate of sample i along either axis.
    static constexpr float coordinate(int i) { return float(i) / float(n - 1); }

    float& operator()(int i, int j) { return values[std::size_t(j * n + i)]; }
    float operator()(int i, int j) const { return values[std::size_t(j * n + i)]; }

    float lookup(float x, float y) const {
        const float gx = std::clamp(x, 0.0f, 1.0f) * float(n - 1);
        const float gy = std::clamp(y, 0.0f, 1.0f) * float(n - 1);
        const int i = std::min(int(gx), n - 2), j = std::min(int(gy), n - 2);
        const float fx = gx - float(i), fy = gy - float(j);
        const auto& t = *this;
        return (1.0f - fy) * ((1.0f - fx) * t(i, j) + fx * t(i + 1, j)) +
               fy * ((1.0f - fx) * t(i, j + 1) + fx * t(i + 1, j + 1));
    }
};

}  // namespace glint
