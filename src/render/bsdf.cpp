#include "render/bsdf.h"

#include <algorithm>
#include <glm/geometric.hpp>

namespace glint {

Bsdf::Bsdf(const ShadingParams& p, const glm::vec3& normal, const glm::vec3& coat_normal,
           const glm::vec3& wo)
    : base_(p, normal, wo) {
    if (p.clearcoat > 0.0f) coat_ = CoatLayer(p.clearcoat, p.clearcoat_roughness, coat_normal, wo);
    if (p.sheen_color != glm::vec3(0.0f))
        sheen_ = SheenLayer(p.sheen_color, p.sheen_roughness, normal, wo);
    const float base = base_.is_black() ? 0.0f : base_.albedo_estimate();
    if (!layered()) {
        p_base_ = base > 0.0f ? 1.0f : 0.0f;
        return;
    }
    // Each layer's share of what leaves towards wo, estimated from wo alone.
    const float coat = coat_.albedo();
    const float below_coat = coat_.present() ? 1.0f - coat : 1.0f;
    const float sheen = below_coat * sheen_.albedo();
    const float below_sheen = below_coat * (sheen_.present() ? sheen_.transmittance(wo) : 1.0f);
    const float total = coat + sheen + below_sheen * base;
    if (!(total > 0.0f)) return;
    p_coat_ = coat / total;
    p_sheen_ = sheen / total;
    p_base_ = below_sheen * base / total;
}

glm::vec3 Bsdf::layered_eval(const glm::vec3& wi) const {
    if (is_black()) return glm::vec3(0.0f);
    const glm::vec3 base = p_base_ > 0.0f ? base_.eval(wi) : glm::vec3(0.0f);
    return coat_.eval(wi) +
           coat_.transmittance(wi) * (sheen_.eval(wi) + sheen_.transmittance(wi) * base);
}

float Bsdf::layered_pdf(const glm::vec3& wi) const {
    if (is_black()) return 0.0f;
    return p_coat_ * coat_.pdf(wi) + p_sheen_ * sheen_.pdf(wi) +
           (p_base_ > 0.0f ? p_base_ * base_.pdf(wi) : 0.0f);
}

std::optional<BsdfSample> Bsdf::layered_sample(float u_lobe, glm::vec2 u) const {
    if (is_black()) return std::nullopt;
    std::optional<BsdfSample> bs;
    if (u_lobe < p_coat_) {
        bs = coat_.sample(u);
        if (bs && bs->delta) return BsdfSample{bs->wi, bs->weight / p_coat_, p_coat_, true};
    } else if (u_lobe < p_coat_ + p_sheen_ || !(p_base_ > 0.0f)) {
        bs = sheen_.sample(u);
    } else {
        // Reuse what is left of u_lobe for the base's own choice of lobe.
        const float u_base = std::min((u_lobe - p_coat_ - p_sheen_) / p_base_, 0x1.fffffep-1f);
        bs = base_.sample(u_base, u);
        if (bs && bs->delta)
            return BsdfSample{bs->wi, bs->weight * (base_transmittance(bs->wi) / p_base_),
                              p_base_ * bs->pdf, true, bs->straight};
    }
    if (!bs) return std::nullopt;
    const float p = pdf(bs->wi);
    if (!(p > 0.0f)) return std::nullopt;
    return BsdfSample{bs->wi, eval(bs->wi) / p, p, false};
}

Bsdf bsdf_at(const SurfacePoint& s, const ShadingParams& params, const glm::vec3& normal,
             const Ray& ray) {
    const glm::vec3 coat_normal =
        params.clearcoat > 0.0f ? facing_normals(s, params.clearcoat_normal, ray).shading : normal;
    return Bsdf(params, normal, coat_normal, -glm::normalize(ray.dir));
}

}  // namespace glint
