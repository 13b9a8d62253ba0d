#include "render/anisotropy.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace glint {

Anisotropy anisotropy(float strength_factor, float rotation, const glm::vec3& texel) {
    Anisotropy a;
    a.strength = std::clamp(strength_factor * texel.z, 0.0f, 1.0f);
    glm::vec2 d = 2.0f * glm::vec2(texel) - 1.0f;
    const float length = glm::length(d);
    // A texel at the centre (0.5, 0.5) names no direction; read it as the tangent rather than
    // let 0 / 0 reach the BSDF.
    d = length > 1e-6f ? d / length : glm::vec2(1.0f, 0.0f);
    const float c = std::cos(rotation), s = std::sin(rotation);
    a.direction = {c * d.x - s * d.y, s * d.x + c * d.y};
    return a;
}

AnisotropicRoughness anisotropic_roughness(float alpha, float strength) {
    // GLSL's mix(alpha, 1, k) as the spec writes it: exactly alpha at k = 0 and 1 at k = 1.
    const float k = strength * strength;
    return {alpha * (1.0f - k) + k, alpha};
}

glm::vec3 anisotropy_direction(glm::vec2 direction, const glm::vec3& t, const glm::vec3& b,
                               const glm::vec3& n) {
    const glm::vec3 d = direction.x * t + direction.y * b;
    const glm::vec3 tangential = d - glm::dot(d, n) * n;
    const float length = glm::length(tangential);
    // Only a normal map turned a full right angle lays n along d; any tangent will do then.
    return length > 1e-6f ? tangential / length : Frame(n).t;
}

Frame anisotropic_frame(const glm::vec3& n, const glm::vec3& along) {
    Frame frame;
    frame.n = n;
    frame.t = along;
    frame.b = glm::cross(n, along);
    return frame;
}

}  // namespace glint
