#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>

namespace glint {

/// gamma(n) = n u / (1 - n u), the rounding bound of n floating-point operations (Higham).
constexpr float gamma_bound(int n) {
    constexpr float u = std::numeric_limits<float>::epsilon() * 0.5f;
    return (float(n) * u) / (1.0f - float(n) * u);
}

/// Bound on the rounding error of a point interpolated from triangle corners with barycentrics
/// (b0, b1, b2), per component (pbrt-v4, "Robust Spawned Ray Origins").
inline glm::vec3 barycentric_error(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                                   float b0, float b1, float b2) {
    return gamma_bound(7) * (glm::abs(b0 * p0) + glm::abs(b1 * p1) + glm::abs(b2 * p2));
}

/// The next float above v (below, for next_float_down): std::nextafter towards +-inf, inline
/// (the library call is not), for every v but NaN.
inline float next_float_up(float v) {
    if (std::isinf(v) && v > 0.0f) return v;
    if (v == 0.0f) v = 0.0f;  // -0 steps up as +0 does.
    const uint32_t bits = std::bit_cast<uint32_t>(v);
    return std::bit_cast<float>(v >= 0.0f ? bits + 1 : bits - 1);
}
inline float next_float_down(float v) {
    return -next_float_up(-v);
}

/// Moves a surface point off the surface, towards the side of direction w, by just more than
/// its error bound, so that a ray leaving it cannot hit the surface it starts on. The offset is
/// proportional to the coordinates' magnitude, so it works at every scene scale.
inline glm::vec3 offset_ray_origin(const glm::vec3& p, const glm::vec3& p_error, const glm::vec3& n,
                                   const glm::vec3& w) {
    const float side = glm::dot(w, n) < 0.0f ? -1.0f : 1.0f;
    const glm::vec3 offset = (side * glm::dot(glm::abs(n), p_error)) * n;
    glm::vec3 po = p + offset;
    // Step one more float along the normal's side on every axis it has a component on: the
    // error bound is exactly 0 for a plane through a coordinate origin (a floor at y = 0), and
    // the origin must still end up strictly on the chosen side. There, one float is a
    // subnormal, and a subnormal origin makes the arithmetic of every box and triangle test
    // that meets it take a microcode assist (rays from the default scene's floor ran at half
    // speed), so such a coordinate goes to +-2^-100 instead: still far below anything a scene
    // resolves, and normal.
    constexpr float tiny = 0x1p-100f;
    for (int i = 0; i < 3; ++i) {
        const float dir = side * n[i];
        if (dir > 0.0f)
            po[i] = next_float_up(po[i]);
        else if (dir < 0.0f)
            po[i] = next_float_down(po[i]);
        if (dir != 0.0f && std::abs(po[i]) < tiny) po[i] = dir > 0.0f ? tiny : -tiny;
    }
    return po;
}

}  // namespace glint
