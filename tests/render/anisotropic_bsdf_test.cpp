// KHR_materials_anisotropy in the metallic-roughness BSDF: strength 0 is isotropic GGX, and the
// stretched lobes sample, evaluate and conserve energy as the isotropic ones do.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "render/bsdf.h"
#include "render/bsdf_test_helpers.h"
#include "render/microfacet.h"
#include "render/rng.h"

namespace glint {
namespace {

const glm::vec3 up(0, 0, 1);

ShadingParams anisotropic(float metallic, float roughness, float strength,
                          glm::vec3 along = glm::vec3(1, 0, 0)) {
    ShadingParams p;
    p.base_color = glm::vec3(0.9f, 0.7f, 0.4f);
    p.metallic = metallic;
    p.roughness = roughness;
    p.anisotropy = strength;
    p.anisotropy_direction = along;
    return p;
}

TEST(AnisotropicBsdf, StrengthZeroIsIsotropicBitForBit) {
    ShadingParams iso = anisotropic(0.5f, 0.4f, 0.0f);
    ShadingParams turned = anisotropic(0.5f, 0.4f, 0.0f, glm::normalize(glm::vec3(1, 1, 0)));
    const glm::vec3 wo = direction(0.6f, 1.0f);
    const Bsdf a(iso, up, wo), b(turned, up, wo);
    Rng rng(3, 5, 7, 9);
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 wi = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        ASSERT_EQ(a.eval(wi), b.eval(wi));
        ASSERT_EQ(a.pdf(wi), b.pdf(wi));
    }
}

TEST(AnisotropicBsdf, SamplingEvaluationAndDensityAgree) {
    const glm::vec3 diagonal = glm::normalize(glm::vec3(1, 2, 0));
    for (float metallic : {0.0f, 1.0f})
        for (float strength : {0.5f, 1.0f})
            for (float roughness : {0.2f, 0.6f})
                for (float c : {0.3f, 0.9f}) {
                    SCOPED_TRACE(testing::Message()
                                 << "metallic " << metallic << " strength " << strength
                                 << " roughness " << roughness << " cos " << c);
                    expect_sampling_agrees(
                        Bsdf(anisotropic(metallic, roughness, strength, diagonal), up,
                             direction(c)),
                        1.01f);
                }
}

TEST(AnisotropicBsdf, IsReciprocal) {
    Rng rng(8, 6, 4, 2);
    const glm::vec3 along = glm::normalize(glm::vec3(2, -1, 0));
    for (float strength : {0.4f, 1.0f})
        for (int i = 0; i < 100; ++i) {
            const ShadingParams p = anisotropic(0.5f, 0.3f, strength, along);
            const glm::vec3 a =
                direction(0.05f + 0.95f * rng.next_float(), 6.3f * rng.next_float());
            const glm::vec3 b =
                direction(0.05f + 0.95f * rng.next_float(), 6.3f * rng.next_float());
            const glm::vec3 fab = Bsdf(p, up, a).eval(b) / b.z;
            const glm::vec3 fba = Bsdf(p, up, b).eval(a) / a.z;
            for (int k = 0; k < 3; ++k) ASSERT_NEAR(fab[k], fba[k], 1e-4f * fab[k] + 1e-6f);
        }
}

TEST(AnisotropicBsdf, WhiteMetalKeepsItsEnergyFromEveryAzimuth) {
    // Strength 1 widens the lobe to alpha 1 along the direction while it stays alpha across;
    // the multiple-scattering lobe, read from the anisotropic albedo table, must bring the white
    // metal to 1 from every side: along the direction (phi 0), across it and between. An
    // isotropic width of equal Lambda gave 1.22 along and 0.53 across here.
    for (float strength : {0.5f, 1.0f})
        for (float roughness : {0.2f, 0.5f})
            for (float c : {0.999f, 0.5f, 0.2f})
                for (float phi : {0.0f, 0.25f * pi, 0.5f * pi}) {
                    SCOPED_TRACE(testing::Message() << "strength " << strength << " roughness "
                                                    << roughness << " cos " << c << " phi " << phi);
                    ShadingParams p = anisotropic(1.0f, roughness, strength);
                    p.base_color = glm::vec3(1.0f);
                    const Albedo a = albedo(Bsdf(p, up, direction(c, phi)), 100000);
                    EXPECT_NEAR(a.sampled.x, 1.0f, 0.015f);
                }
}

/// E(wo) of the single-scattering anisotropic lobe with F = 1 by visible-normal sampling.
double single_scattering_albedo(const glm::vec3& wo, glm::vec2 alpha) {
    Rng rng(1, 2, 3, 4);
    constexpr int n = 100000;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const glm::vec3 h =
            ggx::sample_visible_normal(wo, alpha, {rng.next_float(), rng.next_float()});
        const glm::vec3 wi = -glm::reflect(wo, h);
        if (wi.z > 0.0f) sum += ggx::masking_shadowing(wo, wi, alpha) / ggx::masking(wo, alpha);
    }
    return sum / n;
}

TEST(AnisotropicAlbedo, TableMatchesTheIntegralAndIgnoresAzimuthAtNormalIncidence) {
    // Off the grid (widths 0.9 and 0.07, azimuths between its nodes): within 0.01 of the Monte
    // Carlo integral (whose own error is about 0.002); 0.008 at worst, near grazing.
    for (const glm::vec2 alpha :
         {glm::vec2(0.9f, 0.07f), glm::vec2(0.07f, 0.9f), glm::vec2(0.45f, 0.3f)})
        for (float c : {0.95f, 0.55f, 0.25f})
            for (float phi : {0.1f, 0.7f, 1.3f, 2.5f}) {
                const glm::vec3 wo = direction(c, phi);
                EXPECT_NEAR(ggx::directional_albedo(wo, alpha), single_scattering_albedo(wo, alpha),
                            0.01)
                    << alpha.x << " " << alpha.y << " cos " << c << " phi " << phi;
            }
    // Straight on, the azimuth cannot matter: no step between a tilt along and across.
    const glm::vec2 alpha(1.0f, 0.04f);
    const float along = ggx::directional_albedo(direction(0.9999f, 0.0f), alpha);
    const float across = ggx::directional_albedo(direction(0.9999f, 0.5f * pi), alpha);
    EXPECT_NEAR(along, across, 1e-3f);
    // Equal widths read the isotropic table, bit for bit.
    EXPECT_EQ(ggx::directional_albedo(direction(0.4f, 1.0f), glm::vec2(0.3f)),
              ggx::directional_albedo(0.4f, 0.3f));
    EXPECT_EQ(ggx::average_albedo(glm::vec2(0.3f)), ggx::average_albedo(0.3f));
}

TEST(AnisotropicBsdf, TheHighlightStretchesAcrossTheDirection) {
    // Reflected light spreads in the plane of the direction: for a view along +Z, a light tilted
    // along the anisotropy direction keeps more of the highlight than one tilted across it.
    const Bsdf bsdf(anisotropic(1.0f, 0.2f, 1.0f), up, up);
    const float along = bsdf.eval(glm::normalize(glm::vec3(0.5f, 0, 1))).x;
    const float across = bsdf.eval(glm::normalize(glm::vec3(0, 0.5f, 1))).x;
    EXPECT_GT(along, 5.0f * across);
}

}  // namespace
}  // namespace glint
