#pragma once

#include <glm/vec2.hpp>
#include <string_view>
#include <vector>

namespace glint {

/// The pixel reconstruction filter (default radii in brackets).
enum class FilterKind {
    box,       ///< A square, every sample weight 1 [0.5: the pixel itself].
    gaussian,  ///< sigma = radius / 3, shifted to reach 0 at the radius [1.5, as pbrt-v4].
    mitchell,  ///< Mitchell-Netravali, B = C = 1/3, stretched to the radius; negative lobes [2].
};

/// The filter's default radius in pixels.
float default_filter_radius(FilterKind kind);

/// Parses "box" / "gaussian" / "mitchell"; returns false for anything else.
bool parse_filter(std::string_view name, FilterKind& out);

/// Where one sample lands relative to its pixel's top-left corner, and its weight.
struct FilterSample {
    glm::vec2 offset;     ///< Film offset from the pixel corner (x, y), in pixels.
    float weight = 1.0f;  ///< The sign of the filter there: the estimate is Σ w·L / Σ w.
};

/// Filter importance sampling (Ernst et al. 2006, as in pbrt-v4): instead of splatting each
/// sample into every pixel the filter covers, each pixel draws its own samples' film offsets from
/// the filter's distribution, so pixels never depend on their neighbours (regions and tiles give
/// the same bits as whole frames). The filter is separable; each axis maps its coordinate of the
/// unit-square point through the inverse CDF of |f|, tabulated once, and the sample carries
/// sign(f) as its weight.
class PixelFilter {
  public:
    /// radius <= 0 means the kind's default.
    explicit PixelFilter(FilterKind kind = FilterKind::box, float radius = 0.0f);

    FilterKind kind() const { return kind_; }
    float radius() const { return radius_; }
    /// The 1D filter f(x), x in pixels from the centre; the 2D filter is f(x) f(y).
    float eval(float x) const;
    /// Maps u in [0, 1)^2 to a sample. The default box: the offset is u itself (bit for bit).
    /// Others: the centre plus an offset distributed as |f|; u = (0.5, 0.5) maps to the exact
    /// pixel centre.
    FilterSample sample(glm::vec2 u) const;

  private:
    /// Inverse CDF of |f| on [0, radius], for t in [0, 1].
    float sample_half_axis(float t) const;

    FilterKind kind_;
    float radius_;
    std::vector<float> cdf_;  ///< cdf_[i]: mass of |f| on [0, i h], normalised; cdf_.back() = 1.
};

}  // namespace glint
