#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "render/bsdf_sample.h"
#include "render/sampling.h"

namespace glint {

/// KHR_materials_clearcoat's coat: a GGX dielectric of IOR 1.5 (Schlick's Fresnel with
/// f0 = 0.04) and its own roughness and normal, of weight `weight` in [0, 1]. What it does
/// not reflect reaches the layers below; Bsdf scales them by transmittance().
class CoatLayer {
  public:
    CoatLayer() = default;
    /// `normal` is the coat's unit shading normal, turned to wo's side; wo is unit, world space.
    CoatLayer(float weight, float roughness, const glm::vec3& normal, const glm::vec3& wo);

    /// Whether the coat reflects anything from wo.
    bool present() const { return albedo_ > 0.0f; }
    /// Whether it is a mirror, sampled only as a delta lobe.
    bool delta() const { return delta_; }
    /// weight E(mu_o): the fraction of light from wo that the coat reflects.
    float albedo() const { return albedo_; }

    /// f cos(theta_i) of the coat's rough lobe (0 for a mirror), wi in world space.
    float eval(const glm::vec3& wi) const;
    /// The density with which sample() draws wi (0 for a mirror).
    float pdf(const glm::vec3& wi) const;
    /// A reflected direction by visible-normal sampling; for a mirror, the mirror direction
    /// with weight = the reflected fraction and pdf 1.
    std::optional<BsdfSample> sample(glm::vec2 u) const;

    /// What passes the coat towards and from the layers below, for the pair (wo, wi):
    /// min(1 - weight E(mu_o), 1 - weight E(|mu_i|)), reciprocal and never above 1 - albedo(),
    /// so the coat and what it covers reflect at most what comes in.
    float transmittance(const glm::vec3& wi) const;

  private:
    Frame frame_;
    glm::vec3 wo_{0.0f, 0.0f, 1.0f};  ///< Local.
    float weight_ = 0.0f, alpha_ = 0.0f;
    bool delta_ = false;
    float albedo_ = 0.0f;
};

}  // namespace glint
