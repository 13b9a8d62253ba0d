#pragma once

#include <optional>

#include "scene/scene.h"

namespace glint {

/// Light arriving at a point from a punctual light.
struct LightSample {
    glm::vec3 wi;          ///< Unit direction from the point towards the light.
    float distance;        ///< To the light; +inf for directional lights.
    glm::vec3 irradiance;  ///< At normal incidence, W/m^2 (multiply by cos theta).
};

/// Evaluates a KHR_lights_punctual light at p: inverse-square falloff with the extension's
/// recommended range window, and the smooth cone falloff between inner and outer angles for
/// spot lights. Returns nothing when p receives no light from it.
std::optional<LightSample> illuminate(const Light& light, const glm::vec3& p);

}  // namespace glint
