#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace glint {

constexpr float pi = 3.14159265358979323846f;

/// An orthonormal basis with n as its third axis (Duff et al. 2017, branchless).
struct Frame {
    glm::vec3 t{1.0f, 0.0f, 0.0f}, b{0.0f, 1.0f, 0.0f}, n{0.0f, 0.0f, 1.0f};

    /// The world frame itself.
    Frame() = default;
    explicit Frame(const glm::vec3& normal) : n(normal) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float c = n.x * n.y * a;
        t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
        b = {c, sign + n.y * n.y * a, -n.y};
    }
    glm::vec3 to_world(const glm::vec3& v) const { return v.x * t + v.y * b + v.z * n; }
    glm::vec3 to_local(const glm::vec3& v) const {
        return {glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)};
    }
};

/// A cosine-distributed direction about +Z (Malley's method); its pdf is cos(theta) / pi.
inline glm::vec3 sample_cosine_hemisphere(glm::vec2 u) {
    const float r = std::sqrt(u.x);
    const float phi = 2.0f * pi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x))};
}

/// A direction uniform over the unit sphere (Archimedes' equal-area map); its pdf is 1 / (4 pi).
inline glm::vec3 sample_uniform_sphere(glm::vec2 u) {
    const float z = 1.0f - 2.0f * u.x;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = 2.0f * pi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace glint
