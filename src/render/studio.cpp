#include "render/studio.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "render/equirect.h"

namespace glint {
namespace {

/// A soft box's radiance towards dir: full inside 3/4 of its radius, fading to 0 at its edge.
float box_radiance(const SoftBox& box, const glm::vec3& dir) {
    const float angle =
        std::acos(std::clamp(glm::dot(glm::normalize(box.direction), dir), -1.0f, 1.0f));
    const float radius = glm::radians(box.radius_degrees);
    const float t = std::clamp((radius - angle) / (0.25f * radius), 0.0f, 1.0f);
    return box.radiance * t * t * (3.0f - 2.0f * t);
}

}  // namespace

float studio_radiance(const StudioModel& studio, const glm::vec3& dir) {
    // The room: from the wall at the horizon towards the ceiling above and the floor below,
    // with sqrt(|cos theta|) as the blend, so that the walls' band is broad.
    const float h = std::sqrt(std::abs(dir.y));
    const float room = dir.y >= 0.0f ? studio.wall + (studio.ceiling - studio.wall) * h
                                     : studio.wall + (studio.floor - studio.wall) * h;
    return room + box_radiance(studio.key, dir) + box_radiance(studio.fill, dir) +
           box_radiance(studio.rim, dir);
}

RgbaImage tabulate_studio(const StudioModel& studio, int width, int height) {
    return tabulate_equirect(width, height, [&](int, int, const glm::vec3& dir) {
        return glm::vec3(studio_radiance(studio, dir));
    });
}

}  // namespace glint
