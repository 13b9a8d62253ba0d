#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "render/sampling.h"

namespace glint {

/// KHR_materials_anisotropy's parameters at one point, after the texture is applied.
struct Anisotropy {
    float strength = 0.0f;  ///< In [0, 1]: anisotropyStrength times the texture's blue channel.
    /// Unit direction in (tangent, bitangent) space: the texture's red and green channels mapped
    /// to [-1, 1], turned counter-clockwise by anisotropyRotation.
    glm::vec2 direction{1.0f, 0.0f};
};

/// The texel a material without anisotropyTexture is read as: direction (1, 0), strength 1.
constexpr glm::vec3 default_anisotropy_texel{1.0f, 0.5f, 1.0f};

/// Combines the material's factors with a linear texel of anisotropyTexture (RGB in [0, 1]).
Anisotropy anisotropy(float strength_factor, float rotation, const glm::vec3& texel);

/// The GGX widths of an anisotropic surface, along the anisotropy direction and across it.
struct AnisotropicRoughness {
    float along, across;
};

/// The extension's widths from the isotropic GGX alpha (roughness^2) and the strength:
/// along = mix(alpha, 1, strength^2), across = alpha. Strength 0 gives alpha both ways.
AnisotropicRoughness anisotropic_roughness(float alpha, float strength);

/// The anisotropy direction in world space: direction.x t + direction.y b, made orthogonal to
/// the shading normal n (a normal map tilts n away from the mesh's tangent plane) and unit.
/// t and b are the mesh's tangent and bitangent; the bitangent sign is the caller's.
glm::vec3 anisotropy_direction(glm::vec2 direction, const glm::vec3& t, const glm::vec3& b,
                               const glm::vec3& n);

/// The shading frame whose +X is the unit direction `along`, orthogonal to the unit normal n,
/// and whose +Y is cross(n, along): the frame the anisotropic ggx:: functions work in, with
/// alpha = (along, across) of AnisotropicRoughness.
Frame anisotropic_frame(const glm::vec3& n, const glm::vec3& along);

}  // namespace glint
