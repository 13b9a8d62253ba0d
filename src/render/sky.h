#pragma once

#include <glm/vec3.hpp>

#include "image/rgba_image.h"

namespace glint {

/// A simple analytic clear-day sky, in linear Rec.709 radiance (not a physical model such as
/// Preetham's; chosen to be cheap, smooth and plausible under the neutral tone curve):
///   - above the horizon, a gradient from `horizon` to `zenith` with sqrt(cos theta) as the blend
///     (theta from +Y), so the pale band near the horizon is wide and the zenith deep blue;
///   - a glow around the sun, `glow` x (0.6 exp(80 (cos g - 1)) + 0.25 exp(6 (cos g - 1))) with g
///     the angle to the sun: a tight aureole and a broad haze, faded out at the horizon;
///   - the sun, a uniform disc of angular radius `sun_radius_degrees` (twice the real sun, for
///     softer shadows) whose radiance gives `sun_irradiance` on a surface facing it;
///   - below the horizon, a uniform dim `ground`.
/// The sun sits `sun_elevation_degrees` above the horizon, at `sun_azimuth_degrees` from +Z
/// towards +X; the default puts it in front of the scene (+Z), a little to the right, behind a
/// default-framed camera.
struct SkyModel {
    float sun_elevation_degrees = 35.0f;
    float sun_azimuth_degrees = 30.0f;
    float sun_radius_degrees = 0.5f;
    float sun_irradiance = 4.0f;
    glm::vec3 sun_color{1.0f, 0.94f, 0.84f};  ///< Relative; scaled to sun_irradiance in luminance.
    glm::vec3 zenith{0.22f, 0.42f, 0.90f};
    glm::vec3 horizon{0.75f, 0.85f, 1.0f};
    glm::vec3 glow{1.0f, 0.85f, 0.6f};
    glm::vec3 ground{0.22f, 0.20f, 0.18f};
};

/// The unit direction towards the sun's centre.
glm::vec3 sun_direction(const SkyModel& sky);

/// The sky's radiance seen looking towards dir (unit), sun disc included.
glm::vec3 sky_radiance(const SkyModel& sky, const glm::vec3& dir);

/// The sky as an equirectangular image (equirect.h) for Environment::equirect: each texel holds
/// the smooth sky at its centre plus the sun disc's radiance times the fraction of the texel it
/// covers (estimated with 32x32 stratified points), so the sun keeps its irradiance at any size.
RgbaImage tabulate_sky(const SkyModel& sky, int width = 1024, int height = 512);

}  // namespace glint
