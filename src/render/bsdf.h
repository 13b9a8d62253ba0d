#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "render/bsdf_sample.h"
#include "render/coat_layer.h"
#include "render/material_eval.h"
#include "render/metal_rough_bsdf.h"
#include "render/sheen_layer.h"
#include "render/surface.h"

namespace glint {

/// A glTF material's BSDF at one shading point, seen from one direction: the layers of the
/// specification's Appendix B and the KHR material extensions, top to bottom,
///   f = coat + T_coat (sheen + T_sheen base),
/// with base the metallic-roughness BSDF (MetalRoughBsdf) and each layer's T its albedo
/// scaling of what lies below (min over the two directions of 1 - its directional albedo),
/// which keeps f reciprocal and the sum of layers from reflecting more than comes in.
/// Directions are chosen one lobe at a time in proportion to each layer's albedo from wo, and
/// every non-delta direction is weighted by the whole f over the whole mixture density, so
/// light sampling and BSDF sampling agree (MIS) whatever the layers.
/// A material without coat and sheen costs what MetalRoughBsdf alone does.
class Bsdf {
  public:
    /// `normal` is the shading normal turned to the side wo is on, `coat_normal` the coat's
    /// (KHR_materials_clearcoat's own normal map, else the unmapped shading normal) turned the
    /// same way; wo points away from the surface (towards the viewer); all unit length.
    Bsdf(const ShadingParams& params, const glm::vec3& normal, const glm::vec3& coat_normal,
         const glm::vec3& wo);
    /// Without a separate coat normal: the coat, if any, follows `normal`.
    Bsdf(const ShadingParams& params, const glm::vec3& normal, const glm::vec3& wo)
        : Bsdf(params, normal, normal, wo) {}

    /// f(wo, wi) |cos theta_i| over the non-delta lobes.
    glm::vec3 eval(const glm::vec3& wi) const {
        return layered() ? layered_eval(wi) : base_.eval(wi);
    }
    /// The solid-angle density with which sample() draws wi (non-delta lobes only).
    float pdf(const glm::vec3& wi) const { return layered() ? layered_pdf(wi) : base_.pdf(wi); }
    /// Draws a direction: u_lobe picks the lobe, u the direction within it.
    std::optional<BsdfSample> sample(float u_lobe, glm::vec2 u) const {
        return layered() ? layered_sample(u_lobe, u) : base_.sample(u_lobe, u);
    }

    /// What passes straight on through a smooth thin wall towards wi = -wo, through the layers
    /// above it: f cos of that delta direction, which is what a shadow ray along it carries.
    glm::vec3 straight_through(const glm::vec3& wi) const {
        const glm::vec3 t = base_.straight_through();
        return layered() && t != glm::vec3(0.0f) ? t * base_transmittance(wi) : t;
    }

    /// Whether every lobe is a delta, so that light sampling cannot contribute.
    bool only_delta_lobes() const {
        return !sheen_.present() && (!coat_.present() || coat_.delta()) &&
               (base_.is_black() || base_.only_delta_lobes());
    }
    /// The albedo AOV's and `--integrator albedo`'s colour, from wo: `base_color` as the layers
    /// above let it through, plus what they reflect themselves (the coat white, the sheen its
    /// colour). Each layer's reflectance is its directional albedo from wo, so a white base
    /// under any layers stays at most 1. Without layers it is `base_color` unchanged.
    glm::vec3 albedo(const glm::vec3& base_color) const {
        if (!layered()) return base_color;
        const float under_coat = 1.0f - coat_.albedo();
        return glm::vec3(coat_.albedo()) +
               under_coat * (sheen_.reflectance() + sheen_.transmittance_o() * base_color);
    }

    /// Whether the BSDF reflects or transmits anything at all.
    bool is_black() const { return p_coat_ + p_sheen_ + p_base_ == 0.0f; }

  private:
    /// Without layers every call goes straight to the base, inline: the common case costs what
    /// MetalRoughBsdf alone does.
    bool layered() const { return coat_.present() || sheen_.present(); }
    glm::vec3 layered_eval(const glm::vec3& wi) const;
    float layered_pdf(const glm::vec3& wi) const;
    std::optional<BsdfSample> layered_sample(float u_lobe, glm::vec2 u) const;
    /// What reaches the base through the layers above it, for the pair (wo, wi).
    float base_transmittance(const glm::vec3& wi) const {
        return coat_.transmittance(wi) * sheen_.transmittance(wi);
    }

    MetalRoughBsdf base_;
    CoatLayer coat_;
    SheenLayer sheen_;
    /// Lobe probabilities: the coat, the sheen and the base (which chooses among its own).
    float p_coat_ = 0.0f, p_sheen_ = 0.0f, p_base_ = 0.0f;
};

/// The BSDF of the hit `s` seen along `ray`, `normal` its shading normal turned to the viewer
/// (facing_normals()); a coat's own normal is turned to the viewer the same way.
Bsdf bsdf_at(const SurfacePoint& s, const ShadingParams& params, const glm::vec3& normal,
             const Ray& ray);

}  // namespace glint
