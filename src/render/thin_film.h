#pragma once

#include <glm/vec3.hpp>

namespace glint {

/// KHR_materials_iridescence: the Fresnel reflectance of a base under a thin dielectric film,
/// after Belcour and Barla (2017), "A Practical Extension to Microfacet Theory for the Modeling
/// of Varying Iridescence", in the form the extension's implementation notes give (air outside,
/// phase shifts of 0 or pi, two Fourier terms of the spectral integral, XYZ to linear Rec.709).
/// Pure functions, no allocation: four exp and four cos per call.

/// The extension's defaults: iridescenceIor, iridescenceThicknessMinimum and -Maximum (nm).
inline constexpr float iridescence_default_ior = 1.3f;
inline constexpr float iridescence_default_thickness_min = 100.0f;
inline constexpr float iridescence_default_thickness_max = 400.0f;

/// The RGB reflectance at cos(theta) = `cos_theta` (view or light with the half vector) of a
/// base whose Fresnel alone is Schlick's with `base_f0`, under a film of index `film_ior` and
/// thickness `thickness_nm`, in air. Both of the extension's bases come through their F0: a
/// dielectric's min(((ior - 1) / (ior + 1))^2 specularColor, 1) (times the specular weight
/// with KHR_materials_specular), a metal's baseColor. The film vanishes, leaving
/// schlick_fresnel(base_f0, cos_theta), at thickness 0 and at film_ior 1, and fades out
/// continuously towards either. A film of index below 1 reflects everything beyond its critical
/// angle. Each channel is in [0, 1].
glm::vec3 thin_film_fresnel(float cos_theta, float film_ior, float thickness_nm,
                            const glm::vec3& base_f0);

/// The extension's final Fresnel: mix(base, film, iridescence), iridescence being
/// iridescenceFactor times the red channel of iridescenceTexture. At 0 it returns `base` bit for
/// bit, at 1 `film`.
glm::vec3 iridescence_fresnel_mix(const glm::vec3& base, const glm::vec3& film, float iridescence);

/// The film thickness in nm: mix(thickness_min, thickness_max, texture_g), texture_g being the
/// green channel of iridescenceThicknessTexture; pass 1 without a texture (the extension then
/// uses the maximum).
float iridescence_thickness(float thickness_min, float thickness_max, float texture_g);

}  // namespace glint
