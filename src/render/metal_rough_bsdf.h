#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "render/bsdf_sample.h"
#include "render/dielectric.h"
#include "render/fresnel.h"
#include "render/material_eval.h"
#include "render/sampling.h"

namespace glint {

/// glTF 2.0's metallic-roughness BSDF at one shading point, seen from one direction:
///   mix(dielectric, metal, metallic), where
///   metal      = GGX specular with Schlick's Fresnel towards the base colour, and
///   dielectric = fresnel_mix of a GGX specular layer (KHR_materials_specular weight and colour,
///                KHR_materials_ior's f0) over mix(Lambert diffuse, thin GGX transmission,
///                KHR_materials_transmission), as the specification's Appendix B and the
///                extensions' reference formulas define it.
/// The GGX lobes use height-correlated Smith masking and visible-normal sampling; the energy
/// single scattering loses between microfacets comes back through Kulla and Conty's (2017)
/// multiple-scattering lobe, which is reciprocal and sampled as its own cosine-weighted lobe.
/// The dielectric's multiple-scattering lobe is part of its specular layer: the base beneath
/// receives, per pair of directions, what the layer's single and multiple scattering leave, so
/// a white dielectric reflects no more than a white single-scattering one does.
/// KHR_materials_iridescence replaces both Schlick terms by mix(Schlick, thin-film Fresnel,
/// iridescence) (thin_film.h); the multiple-scattering lobes keep Schlick's average.
/// Roughness near 0 becomes a delta (mirror) lobe. KHR_materials_anisotropy stretches the GGX
/// lobes along its direction (the frame's +X), widening alpha there to mix(alpha, 1, s^2).
/// KHR_materials_diffuse_transmission sends part of the Lambertian lobe to the other side, in its
/// own colour, as a Lambertian BTDF under the same specular layer.
/// Transmission is thin-walled (glTF's model without KHR_materials_volume): light passes to the
/// other side without bending, spread by the GGX lobe mirrored through the surface. A volume
/// (KHR_materials_volume) refracts instead: its dielectric is then
///   mix(specular over diffuse, DielectricInterface, transmission),
/// the glass reflecting and refracting by the exact Fresnel term of ShadingParams::relative_ior
/// (as Cycles' Principled BSDF and Blender's glTF importer read the same material).
class MetalRoughBsdf {
  public:
    /// `normal` is the shading normal turned to the side wo is on; wo points away from the
    /// surface (towards the viewer), both unit length.
    MetalRoughBsdf(const ShadingParams& params, const glm::vec3& normal, const glm::vec3& wo);

    /// f(wo, wi) |cos theta_i| over the non-delta lobes.
    glm::vec3 eval(const glm::vec3& wi) const {
        return is_black() ? glm::vec3(0.0f) : eval_local(frame_.to_local(wi));
    }
    /// The solid-angle density with which sample() draws wi (non-delta lobes only).
    float pdf(const glm::vec3& wi) const {
        return is_black() ? 0.0f : pdf_local(frame_.to_local(wi));
    }
    /// Draws a direction: u_lobe picks the lobe, u the direction within it.
    std::optional<BsdfSample> sample(float u_lobe, glm::vec2 u) const;

    /// Whether every lobe is a delta, so that light sampling cannot contribute.
    bool only_delta_lobes() const {
        return p_diffuse_ == 0.0f && p_diffuse_transmission_ == 0.0f && delta_;
    }
    /// Whether the BSDF reflects or transmits anything at all.
    bool is_black() const {
        return p_diffuse_ + p_multiple_ + p_specular_ + p_transmission_ + p_diffuse_transmission_ +
                   p_glass_ ==
               0.0f;
    }
    /// What a smooth thin wall lets straight through from wo to -wo (f cos over that delta
    /// direction); zero unless the material has such a lobe.
    glm::vec3 straight_through() const {
        return delta_ && p_transmission_ > 0.0f
                   ? under_weight(wo_.z, 0.0f) * transmission_ * base_color_
                   : glm::vec3(0.0f);
    }
    /// Whether a direction below the surface crosses into (or out of) a volume, refracted.
    bool refracts() const { return glass_weight_ > 0.0f; }
    /// An estimate of the directional albedo seen from wo (exact for the multiple-scattering
    /// lobe), by which the lobes are chosen; layers above use it to choose between themselves.
    float albedo_estimate() const { return albedo_estimate_; }

  private:
    /// Schlick's Fresnel of reflectance f0 at cos(theta) = c, under the iridescent film where
    /// KHR_materials_iridescence puts one.
    glm::vec3 fresnel(const glm::vec3& f0, float c) const {
        return iridescence_ > 0.0f ? iridescent_fresnel(f0, c) : schlick_fresnel(f0, c);
    }
    glm::vec3 iridescent_fresnel(const glm::vec3& f0, float c) const;
    /// Dielectric Fresnel reflectance (RGB) and metal reflectance at cos(theta) = c.
    glm::vec3 dielectric_fresnel(float c) const;
    glm::vec3 metal_fresnel(float c) const;
    /// The weight of the layer under the dielectric specular one (diffuse and transmission) at
    /// the half-vector cosine c, for directions whose multiple scattering (times pi) is `ms`.
    float under_weight(float c, float ms) const;
    /// f cos for a reflected local direction (wi.z > 0) or a transmitted one (wi.z < 0).
    glm::vec3 eval_local(const glm::vec3& wi) const {
        return refracts() ? eval_volume(wi) : eval_surface(wi);
    }
    /// The surface's own lobes, and those with a volume's glass lobe.
    glm::vec3 eval_surface(const glm::vec3& wi) const;
    glm::vec3 eval_volume(const glm::vec3& wi) const;
    float pdf_local(const glm::vec3& wi) const;

    Frame frame_;
    glm::vec3 wo_;  ///< Local.
    glm::vec3 base_color_;
    float metallic_, transmission_;
    /// KHR_materials_diffuse_transmission: the share of the Lambertian lobe sent through to the
    /// other side, and the colour it takes there.
    float diffuse_transmission_;
    glm::vec3 diffuse_transmission_color_;
    float specular_weight_;
    /// The weights of the opaque dielectric (specular over diffuse) and of the glass lobe: 1 -
    /// metallic and 0 unless the material is a volume, which gives the glass its transmission.
    float dielectric_weight_, glass_weight_ = 0.0f;
    std::optional<DielectricInterface> glass_;  ///< Set for volumes seen from above.
    glm::vec3 dielectric_f0_;
    glm::vec2 alpha_;  ///< GGX widths along the frame's +X and +Y (equal unless anisotropic).
    bool delta_;       ///< The GGX lobes are mirrors.
    /// No lobe has a Fresnel or microfacet term: no specular layer, no metal, no thin
    /// transmission. Such a material (a Lambertian one) skips evaluating them, which would
    /// give zero anyway.
    bool diffuse_only_;
    /// KHR_materials_iridescence: the film's weight (0 = none), index and thickness in nm.
    float iridescence_, film_ior_, film_thickness_;
    /// Fresnel factors (F_ms) of the multiple-scattering lobes; the dielectric's carries the
    /// specular weight.
    glm::vec3 multiple_dielectric_{0.0f}, multiple_metal_{0.0f};
    /// Lobe probabilities (diffuse, multiple scattering, GGX reflection, thin GGX transmission,
    /// glass).
    float p_diffuse_ = 0.0f, p_multiple_ = 0.0f, p_specular_ = 0.0f, p_transmission_ = 0.0f,
          p_diffuse_transmission_ = 0.0f, p_glass_ = 0.0f;
    float albedo_estimate_ = 0.0f;
};

}  // namespace glint
