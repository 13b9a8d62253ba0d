#include "render/punctual_light.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace glint {

std::optional<LightSample> illuminate(const Light& light, const glm::vec3& p) {
    const glm::vec3 power = light.color * light.intensity;
    if (light.type == LightType::directional)
        return LightSample{-light.direction, std::numeric_limits<float>::infinity(), power};

    const glm::vec3 to_light = light.position - p;
    const float d2 = glm::dot(to_light, to_light);
    if (!(d2 > 0.0f)) return std::nullopt;
    const float d = std::sqrt(d2);
    const glm::vec3 wi = to_light / d;
    float attenuation = 1.0f / d2;
    if (light.range > 0.0f) {
        // The extension's recommended window: reaches zero at `range` without a hard edge.
        const float r = d / light.range;
        attenuation *= std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
    }
    if (light.type == LightType::spot) {
        // The extension's reference cone falloff (smooth between the cones, squared).
        const float cos_outer = std::cos(light.outer_cone);
        const float cos_inner = std::cos(light.inner_cone);
        const float scale = 1.0f / std::max(0.001f, cos_inner - cos_outer);
        const float offset = -cos_outer * scale;
        const float cd = glm::dot(light.direction, -wi);
        float falloff = std::clamp(cd * scale + offset, 0.0f, 1.0f);
        attenuation *= falloff * falloff;
    }
    if (!(attenuation > 0.0f)) return std::nullopt;
    return LightSample{wi, d, power * attenuation};
}

}  // namespace glint
