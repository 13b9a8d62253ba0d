#include "render/dielectric.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "render/fresnel.h"
#include "render/lookup_table.h"
#include "render/microfacet.h"
#include "render/thin_film.h"

namespace glint {
namespace {

float average(const glm::vec3& v) {
    return (v.x + v.y + v.z) / 3.0f;
}

/// The microfacet normal that takes wo to wi, on wo's side: the half vector for reflection, the
/// generalized half vector eta wi + wo (Walter et al., eq. 16) for refraction. None when wi is
/// not reachable from wo through any facet seen from its front.
std::optional<glm::vec3> facet_normal(const glm::vec3& wo, const glm::vec3& wi, float eta) {
    const bool reflect = wi.z > 0.0f;
    glm::vec3 h = reflect ? wo + wi : eta * wi + wo;
    const float len2 = glm::dot(h, h);
    if (!(len2 > 0.0f)) return std::nullopt;
    h /= std::sqrt(len2);
    if (h.z < 0.0f) h = -h;
    const float cos_oh = glm::dot(wo, h), cos_ih = glm::dot(wi, h);
    if (!(cos_oh > 0.0f) || (reflect ? !(cos_ih > 0.0f) : !(cos_ih < 0.0f))) return std::nullopt;
    return h;
}

/// E(mu, alpha, eta) for eta above 1 (into the denser side) and below (out of it, where total
/// internal reflection keeps what cannot leave), on grids of table_size over mu, alpha in
/// [0, 1] and eta in [1, 3] (or its inverse). With visible-normal sampling the weight of a
/// facet h is exactly F(wo.h) G2 / G1(wo) for the reflected direction plus (1 - F) G2 / G1 for
/// the refracted one, where each exists; both are averaged over stratified facets.
struct DielectricAlbedoTables {
    static constexpr int table_size = 16;
    static constexpr float max_eta = 3.0f;
    std::array<LookupTable2D<table_size>, table_size> entering, leaving;

    static float eta_at(int k) { return 1.0f + (max_eta - 1.0f) * float(k) / (table_size - 1); }

    static DielectricAlbedoTables compute() {
        DielectricAlbedoTables t;
        for (int k = 0; k < table_size; ++k) {
            fill(t.entering[std::size_t(k)], eta_at(k));
            fill(t.leaving[std::size_t(k)], 1.0f / eta_at(k));
        }
        return t;
    }

    static void fill(LookupTable2D<table_size>& table, float eta) {
        constexpr int strata = 16;
        for (int j = 0; j < table_size; ++j) {
            const float alpha = std::max(1e-3f, table.coordinate(j));
            for (int i = 0; i < table_size; ++i) {
                const float mu = std::max(1e-3f, table.coordinate(i));
                const glm::vec3 wo(std::sqrt(1.0f - mu * mu), 0.0f, mu);
                const float g1 = ggx::masking(wo, alpha);
                double sum = 0.0;
                for (int a = 0; a < strata; ++a)
                    for (int b = 0; b < strata; ++b) {
                        const glm::vec2 u((float(a) + 0.5f) / strata, (float(b) + 0.5f) / strata);
                        const glm::vec3 h = ggx::sample_visible_normal(wo, alpha, u);
                        const float cos_oh = glm::dot(wo, h);
                        if (!(cos_oh > 0.0f)) continue;
                        const float f = fresnel_dielectric(cos_oh, eta);
                        const glm::vec3 wr = 2.0f * cos_oh * h - wo;
                        if (wr.z > 0.0f) sum += f * ggx::masking_shadowing(wo, wr, alpha) / g1;
                        const std::optional<glm::vec3> wt = refract(wo, h, eta);
                        if (wt && wt->z < 0.0f)
                            sum += (1.0f - f) * ggx::masking_shadowing(wo, *wt, alpha) / g1;
                    }
                table(i, j) = float(sum / double(strata * strata));
            }
        }
    }

    float lookup(float mu, float alpha, float eta) const {
        const bool in = eta >= 1.0f;
        const auto& side = in ? entering : leaving;
        const float e = std::clamp(in ? eta : 1.0f / eta, 1.0f, max_eta);
        const float x = (e - 1.0f) / (max_eta - 1.0f) * float(table_size - 1);
        const int k = std::min(int(x), table_size - 2);
        const float fx = x - float(k);
        return (1.0f - fx) * side[std::size_t(k)].lookup(mu, alpha) +
               fx * side[std::size_t(k + 1)].lookup(mu, alpha);
    }

    /// Both sides' tables flat, entering then leaving.
    std::vector<float> flat() const {
        std::vector<float> out;
        for (const auto* side : {&entering, &leaving})
            for (const LookupTable2D<table_size>& t : *side)
                out.insert(out.end(), t.values.begin(), t.values.end());
        return out;
    }
};

/// DielectricAlbedoTables::compute() as glint-bake-tables wrote it: computing it cost a render
/// with a rough dielectric about 0.14 s, on one thread, at its first lookup.
constexpr DielectricAlbedoTables baked_dielectric_tables = {
#include "render/baked/dielectric_albedo.inc"
};

}  // namespace

float dielectric_albedo(float mu, float alpha, float eta) {
    return baked_dielectric_tables.lookup(mu, alpha, eta);
}

BakedTable dielectric_albedo_table(bool recompute) {
    const std::size_t side = std::size_t(DielectricAlbedoTables::table_size) *
                             DielectricAlbedoTables::table_size *
                             DielectricAlbedoTables::table_size;
    return {"dielectric_albedo.inc",
            recompute ? DielectricAlbedoTables::compute().flat() : baked_dielectric_tables.flat(),
            {side, side}};
}

std::optional<glm::vec3> refract(const glm::vec3& w, const glm::vec3& h, float eta) {
    const float cos_i = glm::dot(w, h);
    const float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0f) return std::nullopt;
    const float cos_t = std::sqrt(1.0f - sin2_t);
    return -w / eta + (cos_i / eta - cos_t) * h;
}

DielectricInterface::DielectricInterface(const glm::vec3& wo, float eta, glm::vec2 alpha,
                                         bool smooth, float specular,
                                         const glm::vec3& specular_color,
                                         const glm::vec3& base_color, const IridescentFilm& film)
    : wo_(wo),
      eta_(eta),
      alpha_(alpha),
      // Between equal indices every microfacet passes light straight on: a delta however rough.
      smooth_(smooth || std::abs(eta - 1.0f) < 1e-3f),
      specular_(std::clamp(specular, 0.0f, 1.0f)),
      specular_color_(glm::clamp(specular_color, 0.0f, 1.0f)),
      base_color_(glm::clamp(base_color, 0.0f, 1.0f)),
      film_{std::clamp(film.weight, 0.0f, 1.0f), film.ior, film.thickness_nm} {
    const Split s = split(wo_.z);
    albedo_estimate_ = average(s.reflected) + average(s.transmitted);
    if (!smooth_) {
        const float e = dielectric_albedo(wo_.z, std::sqrt(alpha_.x * alpha_.y), eta_);
        compensation_ = e > 0.0f ? 1.0f / e : 1.0f;
    }
}

glm::vec3 DielectricInterface::film_fresnel(float cos_oh, float f) const {
    // The film sits on the rarer side's face of the interface; its F0 is the bare interface's.
    const float n = eta_ >= 1.0f ? eta_ : 1.0f / eta_;
    const float f0 = (n - 1.0f) * (n - 1.0f) / ((n + 1.0f) * (n + 1.0f));
    float cos_rare = cos_oh;
    if (eta_ < 1.0f) {
        const float sin2 = (1.0f - cos_oh * cos_oh) / (eta_ * eta_);
        cos_rare = std::sqrt(std::max(0.0f, 1.0f - sin2));
    }
    return iridescence_fresnel_mix(
        glm::vec3(f), thin_film_fresnel(cos_rare, film_.ior, film_.thickness_nm, glm::vec3(f0)),
        film_.weight);
}

DielectricInterface::Split DielectricInterface::split(float cos_oh) const {
    const float f = fresnel_dielectric(cos_oh, eta_);
    // F = 1 exactly only where no refracted direction exists (or at grazing incidence).
    const bool refracts = f < 1.0f;
    const glm::vec3 fr = film_.weight > 0.0f && refracts ? film_fresnel(cos_oh, f) : glm::vec3(f);
    Split s;
    s.reflected = specular_ * fr * specular_color_;
    s.transmitted = refracts ? (1.0f - specular_ * fr) * base_color_ : glm::vec3(0.0f);
    const float r = average(s.reflected), t = average(s.transmitted);
    s.p_reflect = r + t > 0.0f ? r / (r + t) : 1.0f;
    return s;
}

glm::vec3 DielectricInterface::eval(const glm::vec3& wi) const {
    if (smooth_ || wi.z == 0.0f) return glm::vec3(0.0f);
    const std::optional<glm::vec3> h = facet_normal(wo_, wi, eta_);
    if (!h) return glm::vec3(0.0f);
    const float cos_oh = glm::dot(wo_, *h);
    const Split s = split(cos_oh);
    const float dg = ggx::distribution(*h, alpha_) * ggx::masking_shadowing(wo_, wi, alpha_);
    if (wi.z > 0.0f) return s.reflected * (compensation_ * dg / (4.0f * wo_.z));
    // Walter et al. eq. 21 times |cos theta_i|, with the radiance's 1 / eta^2.
    const float cos_ih = glm::dot(wi, *h);
    const float denom = eta_ * cos_ih + cos_oh;
    return s.transmitted *
           (compensation_ * dg * std::abs(cos_ih) * cos_oh / (wo_.z * denom * denom));
}

float DielectricInterface::pdf(const glm::vec3& wi) const {
    if (smooth_ || wi.z == 0.0f) return 0.0f;
    const std::optional<glm::vec3> h = facet_normal(wo_, wi, eta_);
    if (!h) return 0.0f;
    const float cos_oh = glm::dot(wo_, *h);
    const Split s = split(cos_oh);
    const float facet = ggx::pdf_visible_normal(wo_, *h, alpha_);
    if (wi.z > 0.0f) return s.p_reflect * facet / (4.0f * cos_oh);
    // The Jacobian from facet normals to refracted directions (Walter et al. eq. 17).
    const float cos_ih = glm::dot(wi, *h);
    const float denom = eta_ * cos_ih + cos_oh;
    return (1.0f - s.p_reflect) * facet * eta_ * eta_ * std::abs(cos_ih) / (denom * denom);
}

std::optional<BsdfSample> DielectricInterface::sample(float u_lobe, glm::vec2 u) const {
    if (smooth_) {
        const Split s = split(wo_.z);
        if (u_lobe < s.p_reflect) {
            if (s.reflected == glm::vec3(0.0f)) return std::nullopt;
            return BsdfSample{
                {-wo_.x, -wo_.y, wo_.z}, s.reflected / s.p_reflect, s.p_reflect, true};
        }
        const std::optional<glm::vec3> wi = refract(wo_, {0.0f, 0.0f, 1.0f}, eta_);
        if (!wi || s.transmitted == glm::vec3(0.0f)) return std::nullopt;
        const float p = 1.0f - s.p_reflect;
        return BsdfSample{*wi, s.transmitted / (eta_ * eta_ * p), p, true};
    }
    const glm::vec3 h = ggx::sample_visible_normal(wo_, alpha_, u);
    const float cos_oh = glm::dot(wo_, h);
    if (!(cos_oh > 0.0f)) return std::nullopt;
    glm::vec3 wi;
    if (u_lobe < split(cos_oh).p_reflect) {
        wi = 2.0f * cos_oh * h - wo_;
        if (!(wi.z > 0.0f)) return std::nullopt;
    } else {
        const std::optional<glm::vec3> t = refract(wo_, h, eta_);
        if (!t || !(t->z < 0.0f)) return std::nullopt;
        wi = *t;
    }
    const float p = pdf(wi);
    if (!(p > 0.0f)) return std::nullopt;
    return BsdfSample{wi, eval(wi) / p, p, false};
}

}  // namespace glint
