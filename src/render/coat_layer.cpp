#include "render/coat_layer.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "render/fresnel.h"
#include "render/microfacet.h"

namespace glint {
namespace {

/// KHR_materials_clearcoat fixes the coat's IOR at 1.5.
const float coat_f0 = dielectric_f0(1.5f);
/// Below this GGX alpha the coat is a mirror (as the base's lobes are; see MetalRoughBsdf).
constexpr float delta_alpha = 1e-3f;

float coat_fresnel(float c) {
    return coat_f0 + (1.0f - coat_f0) * schlick_weight(c);
}

}  // namespace

CoatLayer::CoatLayer(float weight, float roughness, const glm::vec3& normal, const glm::vec3& wo)
    : frame_(normal),
      wo_(frame_.to_local(wo)),
      weight_(std::clamp(weight, 0.0f, 1.0f)),
      alpha_(std::clamp(roughness, 0.0f, 1.0f) * std::clamp(roughness, 0.0f, 1.0f)),
      delta_(alpha_ < delta_alpha) {
    if (!(weight_ > 0.0f) || !(wo_.z > 0.0f)) {
        weight_ = 0.0f;  // Seen from below its own normal, the coat does nothing.
        return;
    }
    albedo_ =
        weight_ * (delta_ ? coat_fresnel(wo_.z) : ggx::directional_albedo(wo_.z, alpha_, coat_f0));
}

float CoatLayer::eval(const glm::vec3& wi_world) const {
    if (!present() || delta_) return 0.0f;
    const glm::vec3 wi = frame_.to_local(wi_world);
    if (!(wi.z > 0.0f)) return 0.0f;
    const glm::vec3 h = glm::normalize(wo_ + wi);
    return weight_ * coat_fresnel(glm::dot(wo_, h)) * ggx::distribution(h, alpha_) *
           ggx::masking_shadowing(wo_, wi, alpha_) / (4.0f * wo_.z);
}

float CoatLayer::pdf(const glm::vec3& wi_world) const {
    if (!present() || delta_) return 0.0f;
    const glm::vec3 wi = frame_.to_local(wi_world);
    if (!(wi.z > 0.0f)) return 0.0f;
    const glm::vec3 h = glm::normalize(wo_ + wi);
    return ggx::pdf_visible_normal(wo_, h, alpha_) / (4.0f * glm::dot(wo_, h));
}

std::optional<BsdfSample> CoatLayer::sample(glm::vec2 u) const {
    if (!present()) return std::nullopt;
    if (delta_) {
        const glm::vec3 wi(-wo_.x, -wo_.y, wo_.z);
        return BsdfSample{frame_.to_world(wi), glm::vec3(albedo_), 1.0f, true};
    }
    const glm::vec3 h = ggx::sample_visible_normal(wo_, alpha_, u);
    const glm::vec3 wi = frame_.to_world(-glm::reflect(wo_, h));
    const float p = pdf(wi);
    if (!(p > 0.0f)) return std::nullopt;
    return BsdfSample{wi, glm::vec3(eval(wi) / p), p, false};
}

float CoatLayer::transmittance(const glm::vec3& wi_world) const {
    if (!present()) return 1.0f;
    const float mu_i = std::abs(glm::dot(frame_.n, wi_world));
    const float albedo_i =
        weight_ * (delta_ ? coat_fresnel(mu_i) : ggx::directional_albedo(mu_i, alpha_, coat_f0));
    return std::min(1.0f - albedo_, 1.0f - albedo_i);
}

}  // namespace glint
