#pragma once

#include <glm/vec3.hpp>
#include <string_view>

namespace glint {

/// How scene-linear radiance becomes display-referred values in [0, 1] before sRGB encoding.
enum class Tonemap {
    none,     ///< Clip at 1.
    neutral,  ///< Khronos PBR Neutral: colours below ~0.8 pass unchanged, highlights roll off.
    aces,     ///< Stephen Hill's fit of ACES RRT + sRGB ODT: filmic contrast and saturation.
    agx,      ///< AgX (Sobotka; Wrensch's minimal fit): gentle, hue-stable highlight desaturation.
};

/// Parses "none" / "neutral" / "aces" / "agx"; returns false for anything else.
bool parse_tonemap(std::string_view name, Tonemap& out);

/// Exposure (in stops) then the tone curve; the result is linear, in [0, 1].
glm::vec3 tonemap(const glm::vec3& linear, float exposure_ev, Tonemap curve);

}  // namespace glint
