#include "image/tonemap.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

namespace glint {
namespace {

// Khronos PBR Neutral tone mapper (Khronos 3D Commerce, 2024), from its published definition:
// a small toe offset, identity up to the compression start, then a hyperbolic shoulder with a
// desaturation towards white so that bright saturated colours keep their hue.
glm::vec3 pbr_neutral(glm::vec3 c) {
    constexpr float start_compression = 0.8f - 0.04f;
    constexpr float desaturation = 0.15f;
    const float x = std::min(c.r, std::min(c.g, c.b));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    c -= offset;
    const float peak = std::max(c.r, std::max(c.g, c.b));
    if (peak < start_compression) return c;
    constexpr float d = 1.0f - start_compression;
    const float new_peak = 1.0f - d * d / (peak + d - start_compression);
    c *= new_peak / peak;
    const float g = 1.0f - 1.0f / (desaturation * (peak - new_peak) + 1.0f);
    return glm::mix(c, glm::vec3(new_peak), g);
}

}  // namespace

bool parse_tonemap(std::string_view name, Tonemap& out) {
    if (name == "none")
        out = Tonemap::none;
    else if (name == "neutral")
        out = Tonemap::neutral;
    else
        return false;
    return true;
}

glm::vec3 tonemap(const glm::vec3& linear, float exposure_ev, Tonemap curve) {
    glm::vec3 c = glm::max(linear * std::exp2(exposure_ev), glm::vec3(0.0f));
    if (curve == Tonemap::neutral) c = pbr_neutral(c);
    return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
}

}  // namespace glint
