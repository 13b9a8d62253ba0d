#pragma once

#include <glm/vec3.hpp>

#include "render/material_eval.h"

namespace glint {

/// KHR_materials_pbrSpecularGlossiness at one shading point, as glint's metallic-roughness
/// dielectric with KHR_materials_specular. `p` comes with base_color = the diffuse colour
/// (diffuseFactor x diffuseTexture x vertex colour, linear); `specular` is specularFactor x the
/// texture's RGB (linear) and `glossiness` glossinessFactor x its alpha. Returns `p` with
/// base_color, metallic, roughness, ior, specular and specular_color replaced.
ShadingParams from_specular_glossiness(ShadingParams p, glm::vec3 specular, float glossiness);

}  // namespace glint
