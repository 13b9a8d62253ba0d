#pragma once

#include <glm/vec2.hpp>
#include <span>
#include <vector>

namespace glint {

/// One draw from a Distribution1D: the continuous position x in [0, 1), its density there and the
/// segment it fell in.
struct Sample1D {
    float x = 0.0f;
    float pdf = 0.0f;  ///< Density on [0, 1]; the discrete probability of `index` is pdf / size.
    int index = 0;
};

/// A piecewise-constant density on [0, 1] proportional to n non-negative values, one per segment
/// of width 1/n, sampled by inverting its CDF (pbrt-v4's PiecewiseConstant1D). Immutable, so it
/// may be shared between threads. When every value is zero the density is uniform, so sampling
/// still works; integral() then reports the true 0.
class Distribution1D {
  public:
    /// `f` must be non-empty; negative and non-finite values count as zero.
    explicit Distribution1D(std::span<const float> f);

    /// The x whose CDF is u (u in [0, 1)); segments of zero value are never returned.
    Sample1D sample(float u) const;
    /// The density at x in [0, 1]; 0 outside.
    float pdf(float x) const;
    /// The segment x falls in, clamped to [0, size).
    int index_of(float x) const;
    /// The mean of the values: the integral of the step function over [0, 1].
    float integral() const { return integral_; }
    int size() const { return int(f_.size()); }

  private:
    std::vector<float> f_;    ///< The values, negatives and non-finite ones zeroed.
    std::vector<float> cdf_;  ///< size + 1 entries, cdf_[0] = 0, cdf_[size] = 1.
    float integral_ = 0.0f;
};

/// One draw from a Distribution2D: the point in [0, 1)^2, its density there and its cell.
struct Sample2D {
    glm::vec2 p{0.0f};
    float pdf = 0.0f;  ///< Density on [0, 1]^2.
    int col = 0, row = 0;
};

/// A piecewise-constant density on [0, 1]^2 proportional to a `width` x `height` grid of values
/// (row-major, row 0 at y = 0): a marginal distribution over rows and one conditional
/// distribution per row over the columns (pbrt-v4's PiecewiseConstant2D). Immutable.
class Distribution2D {
  public:
    Distribution2D(std::span<const float> f, int width, int height);

    /// The point for two uniform numbers in [0, 1): u.y picks the row, u.x the column.
    Sample2D sample(glm::vec2 u) const;
    /// The density at p in [0, 1]^2.
    float pdf(glm::vec2 p) const;
    /// The mean of the values over the grid.
    float integral() const { return marginal_.integral(); }

  private:
    std::vector<Distribution1D> rows_;
    Distribution1D marginal_;
};

}  // namespace glint
