#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "render/baked_table.h"
#include "render/bsdf_sample.h"

namespace glint {

/// KHR_materials_iridescence's film on a dielectric interface; a weight of 0 is no film.
struct IridescentFilm {
    float weight = 0.0f;
    float ior = 1.3f;
    float thickness_nm = 0.0f;
};

/// The interface between two dielectrics, rough or smooth: the glass lobe of a glTF material
/// that is a volume (KHR_materials_transmission with KHR_materials_volume). Light is reflected
/// with the exact Fresnel reflectance F of the relative index `eta` and refracted with the rest,
/// through GGX microfacets (Walter et al. 2007, "Microfacet Models for Refraction through Rough
/// Surfaces") with visible-normal sampling; below the mirror threshold both are delta lobes.
///   reflection   = specular F specular_color                (KHR_materials_specular),
///   transmission = (1 - specular F) base_color               (none beyond the critical angle).
/// The transmitted radiance is divided by eta^2, as radiance is when it crosses into a denser
/// medium; a path that enters and leaves again gets the factors back. The energy that single
/// scattering loses between microfacets (a third at roughness 1) is given back by scaling both
/// rough lobes by 1 / E(mu_o), E the interface's own directional albedo (Turquin 2019): white
/// rough glass then neither loses nor gains energy, at the price of exact reciprocity.
/// With KHR_materials_iridescence F becomes mix(F, thin-film F, iridescence) per channel, on
/// both sides of the surface: from the denser side the film is evaluated at the angle the light
/// has on the other side (a lossless stack reflects the same from both sides at angles related
/// by Snell's law), and total internal reflection stays total.
/// Everything is in the local shading frame: +Z is the normal on wo's side, and eta is the index
/// of refraction across the surface (below it) over the index on wo's side (above it).
class DielectricInterface {
  public:
    DielectricInterface() = default;
    /// `wo` is local and unit with wo.z > 0; `alpha` are the GGX widths, and `smooth` makes both
    /// lobes deltas. The tints are clamped to [0, 1].
    DielectricInterface(const glm::vec3& wo, float eta, glm::vec2 alpha, bool smooth,
                        float specular, const glm::vec3& specular_color,
                        const glm::vec3& base_color, const IridescentFilm& film = {});

    /// f(wo, wi) |cos theta_i| for a local wi above (reflection) or below (transmission).
    glm::vec3 eval(const glm::vec3& wi) const;
    /// The solid-angle density with which sample() draws wi (rough lobes only).
    float pdf(const glm::vec3& wi) const;
    /// Draws a local direction: u_lobe chooses reflection or transmission (in proportion to what
    /// each carries at the chosen microfacet), u the microfacet.
    std::optional<BsdfSample> sample(float u_lobe, glm::vec2 u) const;

    /// The fraction of light from wo that is reflected or transmitted, estimated from the
    /// macroscopic normal, to choose this lobe against others.
    float albedo_estimate() const { return albedo_estimate_; }
    bool smooth() const { return smooth_; }
    float eta() const { return eta_; }

  private:
    /// What the microfacet with normal h reflects and transmits, per channel, and the
    /// probability of choosing reflection there.
    struct Split {
        glm::vec3 reflected, transmitted;
        float p_reflect;
    };
    Split split(float cos_oh) const;
    /// The film's reflectance at a facet of cos(theta) = cos_oh on wo's side (not totally
    /// reflecting), and the Fresnel term `f` of the bare interface it is mixed with.
    glm::vec3 film_fresnel(float cos_oh, float f) const;

    glm::vec3 wo_{0.0f, 0.0f, 1.0f};
    float eta_ = 1.0f;
    glm::vec2 alpha_{1.0f};
    bool smooth_ = false;
    float specular_ = 1.0f;
    glm::vec3 specular_color_{1.0f}, base_color_{1.0f};
    IridescentFilm film_;
    float compensation_ = 1.0f;  ///< 1 / E(mu_o) of the rough interface.
    float albedo_estimate_ = 0.0f;
};

/// E(mu, alpha, eta): the fraction of light arriving at cos(theta) = mu that a white rough
/// dielectric interface of GGX width alpha and relative index eta reflects or transmits by
/// single scattering (transmitted light counted without the 1 / eta^2 of radiance), from a table
/// over mu, alpha and eta in [1/3, 3], precomputed.
float dielectric_albedo(float mu, float alpha, float eta);

/// dielectric_albedo()'s tables, shipped in render/baked/ (see render/baked_table.h).
BakedTable dielectric_albedo_table(bool recompute);

/// The direction refracted from w (unit, pointing away from the surface on h's side, w.h > 0)
/// through a surface with normal h, with eta the index across over the index on w's side; none
/// beyond the critical angle.
std::optional<glm::vec3> refract(const glm::vec3& w, const glm::vec3& h, float eta);

}  // namespace glint
