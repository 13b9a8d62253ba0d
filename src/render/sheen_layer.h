#pragma once

#include <algorithm>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "render/bsdf_sample.h"
#include "render/sampling.h"

namespace glint {

/// KHR_materials_sheen's layer of fibres (see sheen.h) of colour `color`, over the base
/// material, with Estevez and Kulla's albedo scaling of what lies below (transmittance()).
/// Sampled as a cosine lobe: the distribution is broad, and mostly grazing.
class SheenLayer {
  public:
    SheenLayer() = default;
    /// `normal` is the base's unit shading normal, turned to wo's side; wo is unit, world space.
    SheenLayer(const glm::vec3& color, float roughness, const glm::vec3& normal,
               const glm::vec3& wo);

    bool present() const { return present_; }
    /// The average over channels of the light from wo that the sheen reflects.
    float albedo() const { return albedo_; }
    /// The light from wo that the sheen reflects, per channel: color min(1, E(mu_o)).
    glm::vec3 reflectance() const {
        return present_ ? color_ * std::min(1.0f, e_o_) : glm::vec3(0.0f);
    }
    /// 1 - max(color) min(1, E(mu_o)): the base's share seen from wo alone.
    float transmittance_o() const { return 1.0f - scattered_o_; }

    /// f cos(theta_i), wi in world space.
    glm::vec3 eval(const glm::vec3& wi) const;
    float pdf(const glm::vec3& wi) const;
    std::optional<BsdfSample> sample(glm::vec2 u) const;

    /// min(1 - max(color) E(mu_o), 1 - max(color) E(|mu_i|)), each E at most 1: the base's
    /// share.
    float transmittance(const glm::vec3& wi) const;

  private:
    Frame frame_;
    glm::vec3 wo_{0.0f, 0.0f, 1.0f};  ///< Local.
    glm::vec3 color_{0.0f};
    float roughness_ = 0.0f;
    float strength_ = 0.0f;     ///< max(color).
    float e_o_ = 0.0f;          ///< E(mu_o) of the extension's lobe, above 1 at grazing angles
                                ///< for sheenRoughness below 0.27.
    float scattered_o_ = 0.0f;  ///< max(color) min(1, E(mu_o)).
    float albedo_ = 0.0f;
    float lambda_o_ = 0.0f;  ///< The visibility's Lambda(wo), the same for every wi.
    bool present_ = false;
};

}  // namespace glint
