#include "render/metal_rough_bsdf.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "render/anisotropy.h"
#include "render/fresnel.h"
#include "render/microfacet.h"
#include "render/thin_film.h"

namespace glint {
namespace {

/// Below this GGX alpha the lobes are treated as perfect mirrors: the microfacet density would
/// be too peaked for light sampling to find, and too peaked for float to evaluate well.
constexpr float delta_alpha = 1e-3f;

float max_component(const glm::vec3& v) {
    return std::max(v.x, std::max(v.y, v.z));
}
float average(const glm::vec3& v) {
    return (v.x + v.y + v.z) / 3.0f;
}

/// Schlick's Fresnel averaged over the hemisphere with cosine weight: 2 integral F(mu) mu dmu.
glm::vec3 schlick_average(const glm::vec3& f0) {
    return f0 + (1.0f - f0) / 21.0f;
}

/// The transmitted direction of a thin surface seen as its reflection mirrored to the far side.
glm::vec3 mirror_through_surface(const glm::vec3& w) {
    return {w.x, w.y, -w.z};
}

/// The shading frame: +X along the anisotropy direction where KHR_materials_anisotropy
/// gives one (made orthogonal to this normal, which may be the flipped or geometric one).
Frame shading_frame(const ShadingParams& p, const glm::vec3& normal) {
    if (!(p.anisotropy > 0.0f)) return Frame(normal);
    const glm::vec3 along =
        p.anisotropy_direction - normal * glm::dot(normal, p.anisotropy_direction);
    const float len = glm::length(along);
    return len > 1e-6f ? anisotropic_frame(normal, along / len) : Frame(normal);
}

/// The GGX widths (along +X, along +Y) from the perceptual roughness and the anisotropy.
glm::vec2 ggx_widths(const ShadingParams& p) {
    const float r = std::clamp(p.roughness, 0.0f, 1.0f);
    if (!(p.anisotropy > 0.0f)) return glm::vec2(r * r);
    const AnisotropicRoughness a =
        anisotropic_roughness(r * r, std::clamp(p.anisotropy, 0.0f, 1.0f));
    return {a.along, a.across};
}

}  // namespace

MetalRoughBsdf::MetalRoughBsdf(const ShadingParams& p, const glm::vec3& normal, const glm::vec3& wo)
    : frame_(shading_frame(p, normal)),
      wo_(frame_.to_local(wo)),
      base_color_(glm::clamp(p.base_color, 0.0f, 1.0f)),
      metallic_(std::clamp(p.metallic, 0.0f, 1.0f)),
      transmission_(std::clamp(p.transmission, 0.0f, 1.0f)),
      diffuse_transmission_(std::clamp(p.diffuse_transmission, 0.0f, 1.0f)),
      diffuse_transmission_color_(glm::clamp(p.diffuse_transmission_color, 0.0f, 1.0f)),
      specular_weight_(std::clamp(p.specular, 0.0f, 1.0f)),
      alpha_(ggx_widths(p)),
      delta_(std::max(alpha_.x, alpha_.y) < delta_alpha),
      iridescence_(std::clamp(p.iridescence, 0.0f, 1.0f)),
      film_ior_(p.iridescence_ior),
      film_thickness_(p.iridescence_thickness) {
    dielectric_f0_ = glm::min(dielectric_f0(p.ior) * glm::max(p.specular_color, 0.0f), 1.0f);
    // A volume's transmission is glass beside the opaque dielectric, not a lobe beneath it.
    const bool volume = !p.thin_walled && transmission_ > 0.0f;
    dielectric_weight_ = (1.0f - metallic_) * (volume ? 1.0f - transmission_ : 1.0f);
    if (volume) {
        glass_weight_ = (1.0f - metallic_) * transmission_;
        transmission_ = 0.0f;
    }
    diffuse_only_ = specular_weight_ == 0.0f && metallic_ == 0.0f && transmission_ == 0.0f;
    if (!(wo_.z > 0.0f)) return;  // Seen from below the shading hemisphere: black.
    if (volume)
        glass_.emplace(wo_, p.relative_ior, alpha_, delta_, specular_weight_, p.specular_color,
                       base_color_, IridescentFilm{iridescence_, film_ior_, film_thickness_});

    const float c = wo_.z;
    float single = 1.0f;  // E(mu_o): the albedo of the GGX lobes with F = 1.
    if (!delta_ && !diffuse_only_) {
        const float e_avg = ggx::average_albedo(alpha_);
        multiple_dielectric_ = specular_weight_ * ggx::multiple_scattering_fresnel(
                                                      schlick_average(dielectric_f0_), e_avg);
        multiple_metal_ = ggx::multiple_scattering_fresnel(schlick_average(base_color_), e_avg);
        single = ggx::directional_albedo(wo_, alpha_);
    }
    // Lobe selection in proportion to each lobe's estimated albedo from wo. The multiple-
    // scattering lobe's is exact: it reflects (1 - E(mu_o)) F_ms of the light.
    const float lost = std::max(0.0f, 1.0f - single);
    // What the specular layer leaves for the lobes beneath, uncoloured (all, without one), and
    // what it and the metal reflect.
    const float under =
        diffuse_only_
            ? dielectric_weight_
            : dielectric_weight_ *
                  std::max(0.0f, 1.0f - specular_weight_ * max_component(dielectric_fresnel(c)) -
                                     max_component(multiple_dielectric_) * lost);
    const float spec =
        diffuse_only_
            ? 0.0f
            : single * average(dielectric_weight_ * specular_weight_ * dielectric_fresnel(c) +
                               metallic_ * metal_fresnel(c));
    const float multiple =
        lost * average(dielectric_weight_ * multiple_dielectric_ + metallic_ * multiple_metal_);
    const float diffuse =
        under * (1.0f - transmission_) * (1.0f - diffuse_transmission_) * average(base_color_);
    const float transmitted = under * transmission_ * average(base_color_);
    const float diffuse_transmitted = diffuse_transmission_ > 0.0f
                                          ? under * (1.0f - transmission_) * diffuse_transmission_ *
                                                average(diffuse_transmission_color_)
                                          : 0.0f;
    // Only volumes seen from above have a glass lobe; elsewhere glass_ holds no value to read.
    const float glass = glass_ ? glass_weight_ * glass_->albedo_estimate() : 0.0f;
    const float total = spec + multiple + diffuse + transmitted + diffuse_transmitted + glass;
    if (!(total > 0.0f)) return;
    albedo_estimate_ = total;
    p_specular_ = spec / total;
    p_multiple_ = multiple / total;
    p_diffuse_ = diffuse / total;
    p_transmission_ = transmitted / total;
    p_diffuse_transmission_ = diffuse_transmitted / total;
    p_glass_ = glass / total;
}

glm::vec3 MetalRoughBsdf::iridescent_fresnel(const glm::vec3& f0, float c) const {
    return iridescence_fresnel_mix(
        schlick_fresnel(f0, c), thin_film_fresnel(c, film_ior_, film_thickness_, f0), iridescence_);
}

glm::vec3 MetalRoughBsdf::dielectric_fresnel(float c) const {
    return fresnel(dielectric_f0_, c);
}

glm::vec3 MetalRoughBsdf::metal_fresnel(float c) const {
    return fresnel(base_color_, c);
}

float MetalRoughBsdf::under_weight(float c, float ms) const {
    // fresnel_mix, with the multiple scattering taken out of the base as well: both depend on
    // wo and wi symmetrically, so the BSDF stays reciprocal.
    const float layer = specular_weight_ * max_component(dielectric_fresnel(c)) +
                        max_component(multiple_dielectric_) * ms;
    return dielectric_weight_ * std::max(0.0f, 1.0f - layer);
}

glm::vec3 MetalRoughBsdf::eval_volume(const glm::vec3& wi) const {
    const glm::vec3 glass = glass_weight_ * glass_->eval(wi);
    return wi.z > 0.0f || diffuse_transmission_ > 0.0f ? glass + eval_surface(wi) : glass;
}

glm::vec3 MetalRoughBsdf::eval_surface(const glm::vec3& wi) const {
    const bool reflected = wi.z > 0.0f;
    const glm::vec3 wr = reflected ? wi : mirror_through_surface(wi);  // On wo's side.
    if (!(wr.z > 0.0f)) return glm::vec3(0.0f);
    if (diffuse_only_) {
        // What follows with every Fresnel and microfacet term at zero weight.
        const float lambert = dielectric_weight_ * (wr.z / pi);
        return reflected ? lambert * (1.0f - diffuse_transmission_) * base_color_
                         : lambert * diffuse_transmission_ * diffuse_transmission_color_;
    }
    const glm::vec3 h = glm::normalize(wo_ + wr);
    const float c = std::abs(glm::dot(wo_, h));
    const glm::vec3 fr = dielectric_fresnel(c);
    // The GGX lobe times cos(theta_i): D G2 / (4 cos_o).
    const float ggx = delta_ ? 0.0f
                             : ggx::distribution(h, alpha_) *
                                   ggx::masking_shadowing(wo_, wr, alpha_) / (4.0f * wo_.z);
    const float ms = delta_ ? 0.0f : ggx::multiple_scattering(wo_, wr, alpha_);
    const float under = under_weight(c, ms);
    // Lambert's lobe under the specular layer: base colour above, the diffuse transmission's
    // colour below (KHR_materials_diffuse_transmission).
    const float lambert = under * (1.0f - transmission_) * (wr.z / pi);
    if (!reflected)
        return under * transmission_ * base_color_ * ggx +
               lambert * diffuse_transmission_ * diffuse_transmission_color_;
    const glm::vec3 diffuse = lambert * (1.0f - diffuse_transmission_) * base_color_;
    const glm::vec3 single =
        (dielectric_weight_ * specular_weight_ * fr + metallic_ * metal_fresnel(c)) * ggx;
    const glm::vec3 multiple =
        (dielectric_weight_ * multiple_dielectric_ + metallic_ * multiple_metal_) *
        (ms * wr.z / pi);
    return diffuse + single + multiple;
}

float MetalRoughBsdf::pdf_local(const glm::vec3& wi) const {
    const bool reflected = wi.z > 0.0f;
    const float glass = refracts() ? p_glass_ * glass_->pdf(wi) : 0.0f;
    if (!reflected && refracts() && !(p_diffuse_transmission_ > 0.0f)) return glass;
    const glm::vec3 wr = reflected ? wi : mirror_through_surface(wi);
    if (!(wr.z > 0.0f)) return glass;
    // The cosine lobes: diffuse and multiple scattering above, diffuse transmission below.
    float pdf = (reflected ? p_diffuse_ + p_multiple_ : p_diffuse_transmission_) * wr.z / pi;
    const float p_ggx = reflected ? p_specular_ : p_transmission_;
    if (!delta_ && p_ggx > 0.0f && !(refracts() && !reflected)) {
        // Visible-normal sampling then reflection: pdf(wi) = pdf(h) / (4 |wo.h|).
        const glm::vec3 h = glm::normalize(wo_ + wr);
        const float lobe = ggx::pdf_visible_normal(wo_, h, alpha_) / (4.0f * glm::dot(wo_, h));
        pdf += p_ggx * lobe;
    }
    return pdf + glass;
}

std::optional<BsdfSample> MetalRoughBsdf::sample(float u_lobe, glm::vec2 u) const {
    if (is_black()) return std::nullopt;
    glm::vec3 wi;
    if (p_glass_ > 0.0f && u_lobe >= 1.0f - p_glass_) {
        // The glass reuses what is left of u_lobe to choose between reflection and refraction.
        const float u_glass = std::min((u_lobe - (1.0f - p_glass_)) / p_glass_, 0x1.fffffep-1f);
        const std::optional<BsdfSample> bs = glass_->sample(u_glass, u);
        if (!bs) return std::nullopt;
        if (bs->delta)
            return BsdfSample{frame_.to_world(bs->wi), bs->weight * (glass_weight_ / p_glass_),
                              p_glass_ * bs->pdf, true};
        wi = bs->wi;
    } else if (u_lobe < p_diffuse_ + p_multiple_) {
        wi = sample_cosine_hemisphere(u);  // Diffuse or multiple scattering: both cosine lobes.
    } else if (u_lobe < p_diffuse_ + p_multiple_ + p_diffuse_transmission_) {
        wi = mirror_through_surface(sample_cosine_hemisphere(u));  // Diffuse transmission.
    } else {
        // The probabilities may sum to just under 1: a lobe that does not exist is never picked.
        const float below = p_diffuse_ + p_multiple_ + p_diffuse_transmission_;
        const bool transmit =
            p_transmission_ > 0.0f && (u_lobe >= below + p_specular_ || !(p_specular_ > 0.0f));
        if (!transmit && !(p_specular_ > 0.0f)) return std::nullopt;
        if (delta_) {
            // A mirror reflects about the normal; a smooth thin surface passes light straight on.
            const float c = wo_.z;
            const glm::vec3 fr = dielectric_fresnel(c);
            glm::vec3 weight;
            float p;
            if (transmit) {
                wi = -wo_;
                p = p_transmission_;
                weight = straight_through();
            } else {
                wi = {-wo_.x, -wo_.y, wo_.z};
                p = p_specular_;
                weight = dielectric_weight_ * specular_weight_ * fr + metallic_ * metal_fresnel(c);
            }
            return BsdfSample{frame_.to_world(wi), weight / p, p, true, transmit};
        }
        const glm::vec3 h = ggx::sample_visible_normal(wo_, alpha_, u);
        wi = -glm::reflect(wo_, h);  // wo mirrored about h: 2 (wo . h) h - wo.
        if (!(wi.z > 0.0f)) return std::nullopt;
        if (transmit) wi = mirror_through_surface(wi);
    }
    const float p = pdf_local(wi);
    if (!(p > 0.0f)) return std::nullopt;
    return BsdfSample{frame_.to_world(wi), eval_local(wi) / p, p, false};
}

}  // namespace glint
