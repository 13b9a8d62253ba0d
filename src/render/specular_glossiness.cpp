#include "render/specular_glossiness.h"

#include <algorithm>
#include <glm/common.hpp>

namespace glint {

// The extension's BRDF (its Appendix) is
//   f = F D V + (1 - F) c_diff / pi,  F = Schlick(F0 = specular),  alpha = (1 - glossiness)^2,
//   c_diff = diffuse.rgb * (1 - max(specular.r, specular.g, specular.b)).
// glint's dielectric (render/bsdf.cpp) is
//   f = w F D V + (1 - w max(F)) base_color / pi,  F = Schlick(F0),  alpha = roughness^2,
//   F0 = min(((ior - 1) / (ior + 1))^2 * specular_color, 1),  w = the specular weight.
// With metallic 0, ior 1.5, w = 1, specular_color = specular / 0.04 and roughness =
// 1 - glossiness, both have the same F0, the same GGX lobe and the same diffuse colour. Two
// differences remain, both in glint's favour of energy conservation: the diffuse is weighted
// by 1 - max(F) rather than 1 - F per channel (the same for grey specular, which most assets
// have), and glint adds its multiple-scattering GGX lobe, which the extension omits.
ShadingParams from_specular_glossiness(ShadingParams p, glm::vec3 specular, float glossiness) {
    specular = glm::clamp(specular, 0.0f, 1.0f);
    glossiness = std::clamp(glossiness, 0.0f, 1.0f);
    constexpr float ior = 1.5f;
    // F0 of ior 1.5 exactly as the BSDF computes it, so that F0 comes out as `specular`.
    const float r = (ior - 1.0f) / (ior + 1.0f);
    p.base_color *= 1.0f - std::max({specular.r, specular.g, specular.b});
    p.metallic = 0.0f;
    p.roughness = 1.0f - glossiness;
    p.ior = ior;
    p.specular = 1.0f;
    p.specular_color = specular / (r * r);
    return p;
}

}  // namespace glint
