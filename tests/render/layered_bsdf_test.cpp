// The clear coat and sheen layers over the metallic-roughness BSDF: sampling, density and
// evaluation that agree, reciprocity, energy, and the albedo scaling the tables predict.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "render/bsdf.h"
#include "render/bsdf_test_helpers.h"
#include "render/microfacet.h"
#include "render/rng.h"
#include "render/sheen.h"

namespace glint {
namespace {

const glm::vec3 up(0, 0, 1);

ShadingParams base(float metallic, float roughness) {
    ShadingParams p;
    p.base_color = glm::vec3(0.8f, 0.6f, 0.3f);
    p.metallic = metallic;
    p.roughness = roughness;
    return p;
}

ShadingParams coated(ShadingParams p, float weight, float roughness) {
    p.clearcoat = weight;
    p.clearcoat_roughness = roughness;
    return p;
}

ShadingParams sheened(ShadingParams p, glm::vec3 color, float roughness) {
    p.sheen_color = color;
    p.sheen_roughness = roughness;
    return p;
}

/// A white Lambertian base: albedo exactly 1 from every direction.
ShadingParams white_lambert() {
    ShadingParams p;
    p.base_color = glm::vec3(1.0f);
    p.metallic = 0.0f;
    p.roughness = 1.0f;
    p.specular = 0.0f;
    return p;
}

void expect_consistent(const ShadingParams& p, float cos_o, const char* what) {
    SCOPED_TRACE(testing::Message() << what << " cos " << cos_o);
    expect_sampling_agrees(Bsdf(p, up, direction(cos_o)), 1.005f);
}

TEST(LayeredBsdf, SamplingEvaluationAndDensityAgree) {
    for (float metallic : {0.0f, 1.0f})
        for (float c : {0.25f, 0.85f}) {
            for (float weight : {0.5f, 1.0f})
                for (float roughness : {0.2f, 0.5f, 1.0f})
                    expect_consistent(coated(base(metallic, 0.5f), weight, roughness), c, "coat");
            for (float roughness : {0.1f, 0.4f, 1.0f})
                expect_consistent(
                    sheened(base(metallic, 0.6f), glm::vec3(1.0f, 0.5f, 0.2f), roughness), c,
                    "sheen");
            expect_consistent(
                sheened(coated(base(metallic, 0.4f), 0.7f, 0.3f), glm::vec3(0.6f), 0.5f), c,
                "coat and sheen");
        }
}

TEST(LayeredBsdf, SampleReportsItsOwnEvaluationAndDensity) {
    const ShadingParams p = sheened(coated(base(0.3f, 0.5f), 0.8f, 0.4f), glm::vec3(0.7f), 0.5f);
    const Bsdf bsdf(p, up, direction(0.6f));
    Rng rng(4, 3, 2, 1);
    int drawn = 0;
    for (int i = 0; i < 2000; ++i) {
        const auto bs = bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!bs) continue;
        ++drawn;
        EXPECT_FALSE(bs->delta);
        EXPECT_NEAR(bs->pdf, bsdf.pdf(bs->wi), 1e-4f * bs->pdf);
        const glm::vec3 expected = bsdf.eval(bs->wi) / bs->pdf;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(bs->weight[k], expected[k], 1e-4f * expected[k]);
    }
    EXPECT_GT(drawn, 1800);
}

TEST(LayeredBsdf, IsReciprocal) {
    Rng rng(5, 6, 7, 8);
    const ShadingParams materials[] = {
        coated(base(0.0f, 0.5f), 1.0f, 0.3f), coated(base(1.0f, 0.3f), 0.6f, 0.8f),
        sheened(base(0.0f, 0.7f), glm::vec3(0.9f, 0.4f, 0.1f), 0.3f),
        sheened(coated(base(0.5f, 0.6f), 0.5f, 0.5f), glm::vec3(0.5f), 0.8f)};
    for (const ShadingParams& p : materials)
        for (int i = 0; i < 100; ++i) {
            const glm::vec3 a =
                direction(0.05f + 0.95f * rng.next_float(), 6.3f * rng.next_float());
            const glm::vec3 b =
                direction(0.05f + 0.95f * rng.next_float(), 6.3f * rng.next_float());
            const glm::vec3 fab = Bsdf(p, up, a).eval(b) / b.z;
            const glm::vec3 fba = Bsdf(p, up, b).eval(a) / a.z;
            for (int k = 0; k < 3; ++k)
                ASSERT_NEAR(fab[k], fba[k], 1e-4f * fab[k] + 1e-6f)
                    << "coat " << p.clearcoat << " sheen " << p.sheen_color.x;
        }
}

TEST(LayeredBsdf, WithoutLayersItIsTheBaseBitForBit) {
    // Weight 0 and black sheen are "no layer": the same numbers as the plain base.
    const ShadingParams plain = base(0.4f, 0.5f);
    ShadingParams zero = sheened(coated(plain, 0.0f, 0.5f), glm::vec3(0.0f), 0.5f);
    const glm::vec3 wo = direction(0.7f);
    const Bsdf a(plain, up, wo), b(zero, up, wo);
    Rng rng(1, 1, 2, 3);
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 wi = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        EXPECT_EQ(a.eval(wi), b.eval(wi));
        EXPECT_EQ(a.pdf(wi), b.pdf(wi));
    }
}

/// The albedo the layering predicts from the tables for a coat or sheen over a white
/// Lambertian base, written out: the layer's own E(mu_o) plus the base's light, scaled per
/// direction by min(1 - s E(mu_o), 1 - s E(mu_i)), integrated over mu_i by a midpoint rule.
template <typename LayerAlbedo>
float predicted_albedo(float mu_o, float strength, LayerAlbedo e) {
    const float e_o = strength * e(mu_o);
    double base = 0.0;
    constexpr int steps = 2000;
    for (int i = 0; i < steps; ++i) {
        const double mu_i = (i + 0.5) / steps;  // Cosine-weighted: 2 mu dmu over [0, 1].
        base += 2.0 * mu_i * std::min(1.0f - e_o, 1.0f - strength * e(float(mu_i))) / steps;
    }
    return e_o + float(base);
}

TEST(LayeredBsdf, WhiteFurnaceClearcoatOverWhiteLosesWhatTheTableSays) {
    for (float roughness : {0.0f, 0.3f, 0.7f})
        for (float c : {0.1f, 0.5f, 1.0f}) {
            SCOPED_TRACE(testing::Message() << "coat roughness " << roughness << " cos " << c);
            const float alpha = roughness * roughness;
            const auto coat_albedo = [&](float mu) {
                if (alpha < 1e-3f) return 0.04f + 0.96f * std::pow(1.0f - mu, 5.0f);
                return ggx::directional_albedo(mu, alpha, 0.04f);
            };
            const float expected = predicted_albedo(c, 1.0f, coat_albedo);
            const Albedo a =
                albedo(Bsdf(coated(white_lambert(), 1.0f, roughness), up, direction(c)));
            EXPECT_LE(expected, 1.0f);
            EXPECT_GT(expected, 0.9f);  // The loss is small: the coat reflects what it takes.
            EXPECT_NEAR(a.sampled.x, expected, 0.01f);
            EXPECT_LE(a.sampled.x, 1.005f);
        }
}

TEST(LayeredBsdf, WhiteFurnaceSheenOverWhiteLosesWhatTheTableSays) {
    // From sheenRoughness 0.3 up the extension's lobe reflects at most what comes in, and the
    // sheen with the base it scales loses what the table predicts. Below 0.27 the lobe is
    // scaled down where its albedo would pass 1 (sheen_layer.cpp), which costs a little more:
    // never more than the prediction with E capped at 1, and at most 8 % below it.
    for (float roughness : {0.0f, 0.1f, 0.2f, 0.3f, 0.6f, 1.0f})
        for (float c : {0.05f, 0.3f, 0.7f, 1.0f}) {
            SCOPED_TRACE(testing::Message() << "sheen roughness " << roughness << " cos " << c);
            const auto sheen_albedo = [&](float mu) {
                return std::min(1.0f, sheen::directional_albedo(mu, roughness));
            };
            const float expected = predicted_albedo(c, 1.0f, sheen_albedo);
            const Albedo a = albedo(
                Bsdf(sheened(white_lambert(), glm::vec3(1.0f), roughness), up, direction(c)));
            EXPECT_LE(expected, 1.0f);
            if (roughness >= 0.3f) {
                EXPECT_NEAR(a.sampled.x, expected, 0.01f);
                EXPECT_NEAR(a.uniform.x, expected, 0.015f);
            } else {
                EXPECT_LE(a.sampled.x, expected + 0.01f);
                EXPECT_GT(a.sampled.x, expected - 0.08f);
                EXPECT_NEAR(a.uniform.x, a.sampled.x, 0.015f);
            }
        }
}

TEST(Sheen, AlbedoTableMatchesADirectIntegral) {
    // Uniform hemisphere sampling, independent of the table's cosine-weighted strata.
    for (float roughness : {0.0f, 0.2f, 0.3f, 0.5f, 1.0f})
        for (float mu : {0.03f, 0.2f, 0.6f, 0.95f}) {
            Rng rng(2, 4, 6, 8);
            const glm::vec3 wo = direction(mu, 0.0f);
            double sum = 0.0;
            constexpr int n = 400000;
            for (int i = 0; i < n; ++i) {
                glm::vec3 wi = sample_uniform_sphere({rng.next_float(), rng.next_float()});
                wi.z = std::abs(wi.z);
                sum += sheen::reflectance(wo, wi, roughness) * 2.0 * M_PI / n;
            }
            EXPECT_NEAR(sheen::directional_albedo(mu, roughness), sum, 0.003 + 0.01 * sum)
                << "roughness " << roughness << " mu " << mu;
            // The extension's lobe itself passes 1 at grazing angles below roughness 0.27
            // (1.6 at roughness 0.2 and mu 0.03), which SheenLayer scales away.
            if (roughness >= 0.3f || mu >= 0.2f) {
                EXPECT_LT(sum, 1.0);
            }
        }
}

TEST(Sheen, DistributionIsNormalised) {
    // The Charlie distribution integrates to 1 over the hemisphere of normals, weighted by cos.
    for (float roughness : {0.3f, 0.6f, 1.0f}) {
        double sum = 0.0;
        constexpr int steps = 20000;
        for (int i = 0; i < steps; ++i) {
            const double cos_h = (i + 0.5) / steps;
            sum += sheen::distribution(float(cos_h), roughness) * cos_h * 2.0 * M_PI / steps;
        }
        EXPECT_NEAR(sum, 1.0, 2e-3) << "roughness " << roughness;
    }
}

TEST(LayeredBsdf, SmoothCoatReflectsSchlicksFresnelAsADelta) {
    const float c = 0.4f;
    const ShadingParams p = coated(base(0.0f, 0.8f), 1.0f, 0.0f);
    const Bsdf bsdf(p, up, direction(c));
    EXPECT_FALSE(bsdf.only_delta_lobes());  // The rough base still sees lights.
    Rng rng(9, 9, 9, 9);
    glm::dvec3 mirrored(0.0);
    constexpr int n = 100000;
    for (int i = 0; i < n; ++i)
        if (auto bs = bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()});
            bs && bs->delta) {
            EXPECT_NEAR(glm::length(bs->wi - glm::vec3(-direction(c).x, -direction(c).y, c)), 0.0f,
                        1e-5f);
            mirrored += glm::dvec3(bs->weight) / double(n);
        }
    const float fresnel = 0.04f + 0.96f * std::pow(1.0f - c, 5.0f);
    EXPECT_NEAR(mirrored.x, fresnel, 0.01f);
    EXPECT_NEAR(mirrored.z, fresnel, 0.01f);  // A clear coat is colourless.
}

TEST(LayeredBsdf, RoughCoatFollowsTheSpecificationsSpecularLobe) {
    // At wi = wo mirrored (h = n): coat = F(c) D V c with V the height-correlated Smith term,
    // then the base below scaled by min(1 - E_c(c), 1 - E_c(c)) = 1 - E_c(c).
    const float roughness = 0.5f, alpha = roughness * roughness, c = 0.8f;
    const glm::vec3 wo = direction(c, 0.0f), wi = direction(c, float(M_PI));
    const ShadingParams under = base(0.0f, 0.6f);
    const glm::vec3 base_f = Bsdf(under, up, wo).eval(wi);
    const glm::vec3 f = Bsdf(coated(under, 1.0f, roughness), up, wo).eval(wi);
    const float F = 0.04f + 0.96f * std::pow(1 - c, 5.0f);
    const float a2 = alpha * alpha;
    const float D = 1.0f / (float(M_PI) * a2);
    const float V = 0.5f / (c * std::sqrt(c * c * (1 - a2) + a2) * 2.0f);
    const float t = 1.0f - ggx::directional_albedo(c, alpha, 0.04f);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k], F * D * V * c + t * base_f[k], 2e-5f);
}

TEST(LayeredBsdf, CoatFollowsItsOwnNormal) {
    // A coat tilted away from the base normal reflects about its own normal.
    const glm::vec3 coat_normal = glm::normalize(glm::vec3(0.3f, 0.0f, 1.0f));
    const glm::vec3 wo = coat_normal;  // Head-on to the coat.
    const Bsdf bsdf(coated(base(0.0f, 0.9f), 1.0f, 0.0f), up, coat_normal, wo);
    Rng rng(3, 1, 4, 1);
    int mirrored = 0;
    for (int i = 0; i < 1000; ++i) {
        const auto bs = bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!bs || !bs->delta) continue;
        ++mirrored;
        EXPECT_NEAR(glm::length(bs->wi - coat_normal), 0.0f, 1e-5f);
    }
    EXPECT_GT(mirrored, 10);
}

TEST(LayeredBsdf, AlbedoAovShowsTheBaseThroughTheLayers) {
    // Without layers, the base colour itself, bit for bit.
    const ShadingParams plain = base(0.0f, 0.5f);
    EXPECT_EQ(Bsdf(plain, up, direction(0.7f)).albedo(plain.base_color), plain.base_color);
    // A mirror coat over black at normal incidence: its Fresnel, 0.04, grey.
    ShadingParams black = base(0.0f, 0.5f);
    black.base_color = glm::vec3(0.0f);
    const glm::vec3 coat = Bsdf(coated(black, 1.0f, 0.0f), up, up).albedo(black.base_color);
    EXPECT_NEAR(coat.x, 0.04f, 1e-6f);
    EXPECT_EQ(coat.x, coat.y);
    EXPECT_EQ(coat.x, coat.z);
    // A red sheen over black: red only, its directional albedo.
    const float c = 0.5f;
    const glm::vec3 red =
        Bsdf(sheened(black, glm::vec3(1, 0, 0), 0.5f), up, direction(c)).albedo(black.base_color);
    EXPECT_NEAR(red.x, sheen::directional_albedo(c, 0.5f), 1e-6f);
    EXPECT_EQ(red.y, 0.0f);
    // A white base under a coat and a white sheen: what the layers reflect plus what they let
    // through is all of it.
    ShadingParams white = sheened(coated(white_lambert(), 1.0f, 0.3f), glm::vec3(1.0f), 0.6f);
    for (float cos_o : {0.2f, 0.6f, 1.0f}) {
        const glm::vec3 a = Bsdf(white, up, direction(cos_o)).albedo(white.base_color);
        EXPECT_NEAR(a.x, 1.0f, 1e-5f) << cos_o;
    }
    // A coloured base keeps its hue under a grey sheen but is lightened towards it.
    ShadingParams blue = sheened(base(0.0f, 0.5f), glm::vec3(0.5f), 0.5f);
    blue.base_color = glm::vec3(0.1f, 0.2f, 0.8f);
    const glm::vec3 b = Bsdf(blue, up, direction(0.3f)).albedo(blue.base_color);
    EXPECT_GT(b.x, 0.1f);
    EXPECT_LT(b.z - b.x, 0.7f);  // Less saturated than the base...
    EXPECT_GT(b.z, b.y);         // ...with the same order of channels.
    EXPECT_GT(b.y, b.x);
}

}  // namespace
}  // namespace glint
