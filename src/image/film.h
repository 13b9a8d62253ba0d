#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

namespace glint {

/// Everything the renderer stores per pixel: the estimate, its noise and the first-hit AOVs.
struct FilmPixel {
    glm::vec3 rgb{0.0f};  ///< Scene-linear radiance, the filter-weighted mean of the samples.
    /// 1 for an opaque render; with a transparent background, the coverage (the weighted
    /// fraction of samples that hit geometry), rgb being premultiplied by it. 0: not rendered.
    float alpha = 0.0f;
    float depth = 0.0f;        ///< Z: distance to the centre ray's first hit (+inf: miss).
    glm::vec3 normal{0.0f};    ///< World-space shading normal of the centre ray's first hit.
    glm::vec3 albedo{0.0f};    ///< Base colour at the first hit, averaged over samples.
    glm::vec3 position{0.0f};  ///< World position of the centre ray's first hit (0: miss).
    /// Estimated variance of rgb (of the mean, not of one sample), per channel; +inf when fewer
    /// than 2 samples were kept.
    glm::vec3 variance{0.0f};
    uint32_t samples = 0;  ///< Samples taken, NaN ones dropped from the estimate included.
};

/// A width x height pixel buffer, row 0 at the top.
class Film {
  public:
    Film(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    FilmPixel& at(int x, int y) { return pixels_[index(x, y)]; }
    const FilmPixel& at(int x, int y) const { return pixels_[index(x, y)]; }

  private:
    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width_) + x; }

    int width_;
    int height_;
    std::vector<FilmPixel> pixels_;
};

/// True when both films have the same size and bit-identical pixels (the determinism check).
bool same_bits(const Film& a, const Film& b);

}  // namespace glint
