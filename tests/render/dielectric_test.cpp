// The glass lobe of volumes: the exact Fresnel term, Snell's law, total internal reflection, the
// rough dielectric's sampling against its density and value, and its reciprocity.
#include "render/dielectric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "bsdf_test_helpers.h"
#include "render/fresnel.h"
#include "render/media.h"
#include "render/thin_film.h"

namespace glint {
namespace {

TEST(Fresnel, DielectricMatchesKnownValues) {
    EXPECT_NEAR(fresnel_dielectric(1.0f, 1.5f), 0.04f, 1e-6f);  // ((1.5 - 1) / 2.5)^2.
    EXPECT_NEAR(fresnel_dielectric(1.0f, 1.0f / 1.5f), 0.04f, 1e-6f);
    // At Brewster's angle, tan(theta) = eta, only the perpendicular polarization reflects:
    // R = 0.5 ((cos_i - eta cos_t) / (cos_i + eta cos_t))^2.
    const double theta = std::atan(1.5), t = std::asin(std::sin(theta) / 1.5);
    const double rs = (std::cos(theta) - 1.5 * std::cos(t)) / (std::cos(theta) + 1.5 * std::cos(t));
    EXPECT_NEAR(fresnel_dielectric(float(std::cos(theta)), 1.5f), 0.5 * rs * rs, 1e-6);
    // Total internal reflection beyond the critical angle asin(1 / 1.5) = 41.8 degrees.
    EXPECT_EQ(fresnel_dielectric(std::cos(0.75f), 1.0f / 1.5f), 1.0f);
    EXPECT_LT(fresnel_dielectric(std::cos(0.72f), 1.0f / 1.5f), 1.0f);
    EXPECT_EQ(fresnel_dielectric(0.0f, 1.5f), 1.0f);  // Grazing.
}

TEST(Refract, FollowsSnellsLaw) {
    for (float eta : {1.33f, 1.5f, 2.4f, 1.0f / 1.5f})
        for (float c : {1.0f, 0.8f, 0.5f, 0.2f}) {
            const glm::vec3 w = direction(c);
            const std::optional<glm::vec3> t = refract(w, {0, 0, 1}, eta);
            const float sin_i = std::sqrt(1.0f - c * c);
            if (sin_i / eta >= 1.0f) {
                EXPECT_FALSE(t) << "eta " << eta << " cos " << c;
                continue;
            }
            ASSERT_TRUE(t);
            EXPECT_NEAR(glm::length(*t), 1.0f, 1e-6f);
            EXPECT_LT(t->z, 0.0f);
            EXPECT_NEAR(std::sqrt(1.0f - t->z * t->z), sin_i / eta, 1e-5f);
            // In the plane of incidence, on the far side of the normal.
            EXPECT_NEAR(t->x * w.y - t->y * w.x, 0.0f, 1e-6f);
            EXPECT_LE(t->x * w.x + t->y * w.y, 0.0f);
        }
}

TEST(DielectricInterface, SmoothGlassSplitsByTheExactFresnelTerm) {
    const glm::vec3 wo = direction(0.6f);
    const float f = fresnel_dielectric(0.6f, 1.5f);
    const DielectricInterface glass(wo, 1.5f, glm::vec2(0.0f), true, 1.0f, glm::vec3(1.0f),
                                    glm::vec3(1.0f));
    const auto r = glass.sample(0.5f * f, {0.3f, 0.3f});  // Below F: reflection.
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->delta);
    EXPECT_NEAR(r->pdf, f, 1e-6f);
    EXPECT_NEAR(r->weight.g * r->pdf, f, 1e-6f);
    EXPECT_NEAR(r->wi.z, wo.z, 1e-6f);
    const auto t = glass.sample(0.5f + 0.5f * f, {0.3f, 0.3f});
    ASSERT_TRUE(t);
    EXPECT_TRUE(t->delta);
    EXPECT_NEAR(t->pdf, 1.0f - f, 1e-6f);
    // The radiance entering a denser medium is concentrated by eta^2 into a narrower cone.
    EXPECT_NEAR(t->weight.g * t->pdf, (1.0f - f) / (1.5f * 1.5f), 1e-6f);
    EXPECT_NEAR(glm::length(*refract(wo, {0, 0, 1}, 1.5f) - t->wi), 0.0f, 1e-6f);
}

TEST(DielectricInterface, TotalInternalReflectionReflectsEverything) {
    const DielectricInterface glass(direction(0.3f), 1.0f / 1.5f, glm::vec2(0.0f), true, 1.0f,
                                    glm::vec3(1.0f), glm::vec3(1.0f));
    for (float u : {0.0f, 0.5f, 0.999f}) {
        const auto s = glass.sample(u, {0.5f, 0.5f});
        ASSERT_TRUE(s);
        EXPECT_GT(s->wi.z, 0.0f);
        EXPECT_NEAR(s->weight.r, 1.0f, 1e-6f);
    }
}

TEST(DielectricInterface, TintsReflectionBySpecularAndTransmissionByBaseColour) {
    const glm::vec3 wo = direction(0.8f);
    const float f = fresnel_dielectric(0.8f, 1.5f);
    const DielectricInterface glass(wo, 1.5f, glm::vec2(0.0f), true, 0.5f, {1.0f, 0.5f, 0.0f},
                                    {0.2f, 0.4f, 0.8f});
    const glm::vec3 reflected = 0.5f * f * glm::vec3(1.0f, 0.5f, 0.0f);
    const glm::vec3 transmitted = (1.0f - 0.5f * f) * glm::vec3(0.2f, 0.4f, 0.8f);
    const float p =
        (reflected.x + reflected.y + reflected.z) /
        (reflected.x + reflected.y + reflected.z + transmitted.x + transmitted.y + transmitted.z);
    const auto r = glass.sample(0.0f, {0.5f, 0.5f});
    const auto t = glass.sample(0.9999f, {0.5f, 0.5f});
    ASSERT_TRUE(r && t);
    EXPECT_NEAR(r->pdf, p, 1e-6f);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(r->weight[k] * r->pdf, reflected[k], 1e-6f);
        EXPECT_NEAR(t->weight[k] * t->pdf * 2.25f, transmitted[k], 1e-6f);
    }
}

/// The smooth lobes' reflected and transmitted weights (per channel, radiance's eta^2 taken
/// out) from sample(): reflection at u_lobe 0, transmission at u_lobe just below 1.
struct SmoothSplit {
    glm::vec3 reflected{0.0f}, transmitted{0.0f};
};
SmoothSplit smooth_split(const DielectricInterface& glass) {
    SmoothSplit out;
    if (const auto r = glass.sample(0.0f, {0.5f, 0.5f}); r && r->wi.z > 0.0f)
        out.reflected = r->weight * r->pdf;
    if (const auto t = glass.sample(0x1.fffffep-1f, {0.5f, 0.5f}); t && t->wi.z < 0.0f)
        out.transmitted = t->weight * t->pdf * glass.eta() * glass.eta();
    return out;
}

TEST(DielectricInterface, AnIridescentFilmSetsWhatGlassReflectsAndTransmits) {
    // KHR_materials_iridescence on a volume: F is the film's, from outside and from inside at
    // the angle Snell's law relates it to, and what is not reflected is transmitted.
    const IridescentFilm film{1.0f, 1.3f, 520.0f};
    const float f0 = 0.04f;  // ((1.5 - 1) / (1.5 + 1))^2
    const float c_out = 0.7f;
    const float c_in = std::sqrt(1.0f - (1.0f - c_out * c_out) / (1.5f * 1.5f));
    const glm::vec3 expected = thin_film_fresnel(c_out, 1.3f, 520.0f, glm::vec3(f0));
    ASSERT_GT(glm::length(expected - glm::vec3(fresnel_dielectric(c_out, 1.5f))), 0.01f)
        << "the film must make a difference for this test to mean anything";
    for (const auto& [c, eta] : {std::pair{c_out, 1.5f}, std::pair{c_in, 1.0f / 1.5f}}) {
        SCOPED_TRACE(testing::Message() << "eta " << eta);
        const DielectricInterface glass(direction(c), eta, glm::vec2(0.0f), true, 1.0f,
                                        glm::vec3(1.0f), glm::vec3(1.0f), film);
        const SmoothSplit s = smooth_split(glass);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(s.reflected[k], expected[k], 1e-5f);
            EXPECT_NEAR(s.transmitted[k], 1.0f - expected[k], 1e-5f);
        }
    }
    // Beyond the critical angle the film changes nothing: everything is reflected.
    const DielectricInterface inside(direction(0.3f), 1.0f / 1.5f, glm::vec2(0.0f), true, 1.0f,
                                     glm::vec3(1.0f), glm::vec3(1.0f), film);
    const SmoothSplit tir = smooth_split(inside);
    EXPECT_EQ(tir.reflected, glm::vec3(1.0f));
    EXPECT_EQ(tir.transmitted, glm::vec3(0.0f));
}

TEST(DielectricInterface, AFilmOfWeightZeroIsNoFilm) {
    for (float eta : {1.5f, 1.0f / 1.5f})
        for (float alpha : {0.0f, 0.3f}) {
            const glm::vec3 wo = direction(0.8f);
            const DielectricInterface bare(wo, eta, glm::vec2(alpha), alpha == 0.0f, 1.0f,
                                           glm::vec3(1.0f), glm::vec3(0.9f));
            const DielectricInterface zero(wo, eta, glm::vec2(alpha), alpha == 0.0f, 1.0f,
                                           glm::vec3(1.0f), glm::vec3(0.9f), {0.0f, 1.3f, 400.0f});
            for (float u : {0.01f, 0.5f, 0.99f}) {
                const auto a = bare.sample(u, {0.3f, 0.6f}), b = zero.sample(u, {0.3f, 0.6f});
                ASSERT_EQ(bool(a), bool(b));
                if (!a) continue;
                EXPECT_EQ(a->wi, b->wi);
                EXPECT_EQ(a->weight, b->weight);
                EXPECT_EQ(a->pdf, b->pdf);
            }
        }
}

ShadingParams glass_params(float roughness, float relative_ior) {
    ShadingParams p;
    p.metallic = 0.0f;
    p.roughness = roughness;
    p.transmission = 1.0f;
    p.thin_walled = false;
    p.relative_ior = relative_ior;
    return p;
}

/// The integrals of pdf() and of eval() over the sphere by the midpoint rule on a fine
/// (cos theta, phi) grid: deterministic, where uniform Monte Carlo is too noisy for the narrow
/// refracted lobes.
struct GridIntegral {
    double pdf = 0.0;
    glm::dvec3 eval{0.0};
};
GridIntegral grid_integral(const Bsdf& bsdf, int n = 700) {
    GridIntegral g;
    const double cell = (2.0 / n) * (M_PI / n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 2 * n; ++j) {
            const double z = -1.0 + 2.0 * (i + 0.5) / n, phi = M_PI * (j + 0.5) / n;
            const double r = std::sqrt(1.0 - z * z);
            const glm::vec3 w(float(r * std::cos(phi)), float(r * std::sin(phi)), float(z));
            g.pdf += bsdf.pdf(w) * cell;
            g.eval += glm::dvec3(bsdf.eval(w)) * cell;
        }
    return g;
}

TEST(DielectricInterface, RoughGlassSamplesWhatItEvaluates) {
    // From outside (eta 1.5, 1.33) and from inside (1 / 1.5, where the eta^2 of radiance
    // leaving the denser medium lets the albedo exceed 1, and total internal reflection takes
    // over at grazing angles), at several roughnesses and angles, through the material's BSDF:
    // the mean sample weight is the integral of eval(), and pdf() integrates to the fraction of
    // samples drawn.
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    for (float eta : {1.5f, 1.0f / 1.5f, 1.33f})
        for (float roughness : {0.3f, 1.0f})
            for (float c : {0.9f, 0.2f}) {
                SCOPED_TRACE(testing::Message()
                             << "eta " << eta << " roughness " << roughness << " cos " << c);
                ShadingParams p = glass_params(roughness, eta);
                if (roughness == 0.3f) {  // An iridescent film changes F facet by facet.
                    p.iridescence = 1.0f;
                    p.iridescence_thickness = 450.0f;
                }
                const Bsdf bsdf(p, n, direction(c));
                const GridIntegral g = grid_integral(bsdf);
                const Albedo a = albedo(bsdf, 100000);
                EXPECT_NEAR(g.pdf, a.accepted, 0.01);
                EXPECT_NEAR(a.sampled.g, g.eval.g, 0.015 * g.eval.g);
                EXPECT_LE(a.sampled.g, 1.01f * (eta < 1.0f ? 1.0f / (eta * eta) : 1.0f));
            }
}

TEST(DielectricInterface, RoughGlassNeitherLosesNorGainsEnergy) {
    // Counting transmitted light without the eta^2 of radiance, white glass passes on all that
    // arrives: single scattering alone loses up to a third at roughness 1, and the compensation
    // gives it back (except where the table's interpolation errs).
    EXPECT_NEAR(dielectric_albedo(0.7f, 0.0f, 1.5f), 1.0f, 2e-3f);
    EXPECT_LT(dielectric_albedo(0.2f, 1.0f, 1.5f), 0.85f);
    EXPECT_LT(dielectric_albedo(0.2f, 1.0f, 1.0f / 1.5f), 0.85f);
    for (float eta : {1.5f, 1.0f / 1.5f, 2.4f})
        for (float roughness : {0.4f, 0.7f, 1.0f})
            for (float c : {0.95f, 0.6f, 0.2f}) {
                const Bsdf bsdf(glass_params(roughness, eta), {0, 0, 1}, direction(c));
                Rng rng(3, 1, 4, 1);
                double energy = 0.0;
                constexpr int n = 100000;
                for (int i = 0; i < n; ++i)
                    if (auto bs =
                            bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()}))
                        energy += bs->weight.g * (bs->wi.z < 0.0f ? eta * eta : 1.0f) / n;
                EXPECT_NEAR(energy, 1.0, 0.02)
                    << "eta " << eta << " roughness " << roughness << " cos " << c;
            }
}

TEST(DielectricInterface, RoughGlassIsReciprocalUpToTheSquaredIndices) {
    // For radiance, f(wo, wi) / eta_o^2 = f(wi, wo) / eta_i^2 with eta_o, eta_i the indices on
    // each direction's side (Veach 1997, 5.2). The interface seen from inside is the one seen
    // from outside turned over: (x, y, z) -> (x, -y, -z). The energy compensation, 1 / E(mu_o),
    // is the one factor that is not reciprocal; it is divided out.
    const auto turn = [](const glm::vec3& w) { return glm::vec3(w.x, -w.y, -w.z); };
    const float eta = 1.5f;
    for (float roughness : {0.3f, 0.8f})
        for (float co : {0.9f, 0.4f})
            for (float ci : {0.8f, 0.6f}) {
                const glm::vec3 wo = direction(co, 0.2f);
                const glm::vec3 wi = -direction(ci, 0.6f);  // Below, near the refracted wo.
                const float alpha = roughness * roughness;
                const DielectricInterface outside(wo, eta, glm::vec2(alpha), false, 1.0f,
                                                  glm::vec3(1.0f), glm::vec3(1.0f));
                const DielectricInterface inside(turn(wi), 1.0f / eta, glm::vec2(alpha), false,
                                                 1.0f, glm::vec3(1.0f), glm::vec3(1.0f));
                const float f_out =
                    outside.eval(wi).g / std::abs(wi.z) * dielectric_albedo(wo.z, alpha, eta);
                const float f_in = inside.eval(turn(wo)).g / std::abs(wo.z) *
                                   dielectric_albedo(std::abs(wi.z), alpha, 1.0f / eta);
                ASSERT_GT(f_out, 0.0f);
                EXPECT_NEAR(f_out * eta * eta, f_in, 1e-4f * f_in)
                    << "roughness " << roughness << " cos " << co << " " << ci;
            }
}

TEST(DielectricInterface, EqualIndicesPassLightStraightOnHoweverRough) {
    const glm::vec3 wo = direction(0.7f);
    const DielectricInterface matched(wo, 1.0f, glm::vec2(0.5f), false, 1.0f, glm::vec3(1.0f),
                                      glm::vec3(1.0f));
    EXPECT_TRUE(matched.smooth());
    const auto s = matched.sample(0.5f, {0.2f, 0.7f});
    ASSERT_TRUE(s);
    EXPECT_NEAR(glm::length(s->wi + wo), 0.0f, 1e-6f);
    EXPECT_NEAR(s->weight.g * s->pdf, 1.0f, 1e-6f);
}

TEST(MediumStack, TracksNestedVolumesAndTheirIndices) {
    Material glass, water;
    glass.ior = 1.5f;
    water.ior = 1.33f;
    water.attenuation_distance = 2.0f;
    water.attenuation_color = {0.5f, 1.0f, 0.25f};
    const MediumStack air;
    EXPECT_EQ(air.ior(), 1.0f);
    const MediumStack in_glass = air.crossed(0, glass, 1.5f, true);
    EXPECT_FLOAT_EQ(air.relative_ior(in_glass, 1.5f, true), 1.5f);
    const MediumStack in_water = in_glass.crossed(1, water, 1.33f, true);
    EXPECT_FLOAT_EQ(in_glass.relative_ior(in_water, 1.33f, true), 1.33f / 1.5f);
    EXPECT_NEAR(in_water.absorption().r, std::log(2.0f) / 2.0f, 1e-6f);
    EXPECT_EQ(in_water.absorption().g, 0.0f);
    EXPECT_NEAR(in_water.absorption().b, std::log(4.0f) / 2.0f, 1e-6f);
    // Leaving the water returns to the glass, leaving the glass to air.
    const MediumStack back = in_water.crossed(1, water, 1.33f, false);
    EXPECT_FLOAT_EQ(in_water.relative_ior(back, 1.33f, false), 1.5f / 1.33f);
    EXPECT_EQ(back.absorption(), glm::vec3(0.0f));
    const MediumStack out = back.crossed(0, glass, 1.5f, false);
    EXPECT_TRUE(out.empty());
    EXPECT_FLOAT_EQ(back.relative_ior(out, 1.5f, false), 1.0f / 1.5f);
    // Leaving a volume the path was never in: taken to have been inside it.
    const MediumStack still = air.crossed(0, glass, 1.5f, false);
    EXPECT_TRUE(still.empty());
    EXPECT_FLOAT_EQ(air.relative_ior(still, 1.5f, false), 1.0f / 1.5f);
}

TEST(MediumStack, ForgetsTheOutermostVolumeWhenFull) {
    Material m[MediumStack::capacity + 1];
    MediumStack s;
    for (int i = 0; i <= MediumStack::capacity; ++i) {
        m[i].ior = 1.1f + 0.1f * float(i);
        s = s.crossed(uint32_t(i), m[i], m[i].ior, true);
    }
    EXPECT_FLOAT_EQ(s.ior(), m[MediumStack::capacity].ior);
    for (int i = MediumStack::capacity; i >= 1; --i)
        s = s.crossed(uint32_t(i), m[i], m[i].ior, false);
    EXPECT_TRUE(s.empty());  // Volume 0 was forgotten.
}

TEST(BeerLambert, AbsorbsExponentiallyPerChannel) {
    const glm::vec3 t = beer_lambert({std::log(2.0f), 0.0f, 1.0f}, 3.0f);
    EXPECT_NEAR(t.r, 0.125f, 1e-6f);
    EXPECT_EQ(t.g, 1.0f);
    EXPECT_NEAR(t.b, std::exp(-3.0f), 1e-6f);
    const glm::vec3 forever = beer_lambert({1.0f, 0.0f, 0.0f}, INFINITY);
    EXPECT_EQ(forever, glm::vec3(0.0f, 1.0f, 1.0f));
}

}  // namespace
}  // namespace glint
