#pragma once

#include <glm/vec3.hpp>
#include <vector>

namespace glint {

/// Everything the renderer stores per pixel: the estimate and the first-hit AOVs.
struct FilmPixel {
    glm::vec3 rgb{0.0f};     ///< Scene-linear radiance, averaged over the pixel's samples.
    float alpha = 0.0f;      ///< Coverage: the fraction of samples that hit geometry.
    float depth = 0.0f;      ///< Z: distance to the first hit of the centre sample (+inf: miss).
    glm::vec3 normal{0.0f};  ///< World-space shading normal of the centre sample's first hit.
    glm::vec3 albedo{0.0f};  ///< Base colour at the first hit, averaged over samples.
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

}  // namespace glint
