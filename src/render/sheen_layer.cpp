#include "render/sheen_layer.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "render/sheen.h"

namespace glint {

SheenLayer::SheenLayer(const glm::vec3& color, float roughness, const glm::vec3& normal,
                       const glm::vec3& wo)
    : frame_(normal),
      wo_(frame_.to_local(wo)),
      color_(glm::clamp(color, 0.0f, 1.0f)),
      roughness_(std::clamp(roughness, 0.0f, 1.0f)),
      strength_(std::max(color_.x, std::max(color_.y, color_.z))) {
    if (!(strength_ > 0.0f) || !(wo_.z > 0.0f)) return;
    e_o_ = sheen::directional_albedo(wo_.z, roughness_);
    scattered_o_ = strength_ * std::min(1.0f, e_o_);
    albedo_ = (color_.x + color_.y + color_.z) / 3.0f * std::min(1.0f, e_o_);
    lambda_o_ = sheen::lambda(wo_.z, roughness_);
    present_ = true;
}

glm::vec3 SheenLayer::eval(const glm::vec3& wi) const {
    if (!present_) return glm::vec3(0.0f);
    const glm::vec3 local = frame_.to_local(wi);
    const float f = sheen::reflectance(wo_, lambda_o_, local, roughness_);
    if (!(f > 0.0f)) return glm::vec3(0.0f);
    // Where the fitted visibility lets the lobe reflect more than comes in (grazing angles at
    // sheenRoughness below 0.27), it is scaled down by the larger of the two albedos:
    // reciprocal, an albedo of at most min(1, E(mu_o)), and the extension's lobe elsewhere.
    const float excess =
        std::max({1.0f, e_o_, sheen::directional_albedo(std::abs(local.z), roughness_)});
    return color_ * (f / excess);
}

float SheenLayer::pdf(const glm::vec3& wi) const {
    if (!present_) return 0.0f;
    return std::max(0.0f, glm::dot(frame_.n, wi)) / pi;
}

std::optional<BsdfSample> SheenLayer::sample(glm::vec2 u) const {
    if (!present_) return std::nullopt;
    const glm::vec3 wi = frame_.to_world(sample_cosine_hemisphere(u));
    const float p = pdf(wi);
    if (!(p > 0.0f)) return std::nullopt;
    return BsdfSample{wi, eval(wi) / p, p, false};
}

float SheenLayer::transmittance(const glm::vec3& wi) const {
    if (!present_) return 1.0f;
    const float mu_i = std::abs(glm::dot(frame_.n, wi));
    return std::min(1.0f - scattered_o_,
                    1.0f - strength_ * std::min(1.0f, sheen::directional_albedo(mu_i, roughness_)));
}

}  // namespace glint
