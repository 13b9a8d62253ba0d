#include "render/dispersion.h"

#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>

namespace glint {
namespace {

/// A Gaussian with different widths below and above its centre.
float lobe(float x, float centre, float below, float above) {
    const float t = (x - centre) / (x < centre ? below : above);
    return std::exp(-0.5f * t * t);
}

/// The CIE 1931 2-degree colour matching functions, by Wyman, Sloan and Shirley's (2013)
/// multi-lobe fit.
glm::vec3 cie_xyz(float nm) {
    return {1.056f * lobe(nm, 599.8f, 37.9f, 31.0f) + 0.362f * lobe(nm, 442.0f, 16.0f, 26.7f) -
                0.065f * lobe(nm, 501.1f, 20.4f, 26.2f),
            0.821f * lobe(nm, 568.8f, 46.9f, 40.5f) + 0.286f * lobe(nm, 530.9f, 16.3f, 31.1f),
            1.217f * lobe(nm, 437.0f, 11.8f, 36.0f) + 0.681f * lobe(nm, 459.0f, 26.0f, 13.8f)};
}

glm::vec3 linear_srgb(float nm) {
    // XYZ to linear sRGB (D65), column by column.
    const glm::mat3 to_rgb(3.2406f, -0.9689f, 0.0557f, -1.5372f, 1.8758f, -0.2040f, -0.4986f,
                           0.0415f, 1.0570f);
    return to_rgb * cie_xyz(nm);
}

/// The mean of linear_srgb() over the visible range, per channel (midpoint rule, 0.25 nm).
glm::vec3 mean_srgb() {
    constexpr int steps = 1600;
    glm::dvec3 sum(0.0);
    for (int i = 0; i < steps; ++i)
        sum += glm::dvec3(
            linear_srgb(shortest_wavelength +
                        (longest_wavelength - shortest_wavelength) * (float(i) + 0.5f) / steps));
    return glm::vec3(sum / double(steps));
}

}  // namespace

float dispersive_ior(float ior, float dispersion, float wavelength) {
    if (!(dispersion > 0.0f)) return ior;
    const float abbe = 20.0f / dispersion;
    const float n = ior + (ior - 1.0f) / abbe * (523655.0f / (wavelength * wavelength) - 1.5168f);
    return std::max(n, 1.0f);
}

glm::vec3 wavelength_weight(float wavelength) {
    static const glm::vec3 mean = mean_srgb();  // Immutable once computed; thread-safe.
    return linear_srgb(wavelength) / mean;
}

}  // namespace glint
