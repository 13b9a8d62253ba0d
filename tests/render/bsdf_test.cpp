#include "render/bsdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>
#include <new>

#include "render/bsdf_test_helpers.h"
#include "render/microfacet.h"
#include "render/rng.h"

namespace glint {
namespace {

ShadingParams params(float metallic, float roughness, float transmission = 0.0f,
                     float specular = 1.0f) {
    ShadingParams p;
    p.base_color = glm::vec3(0.8f, 0.6f, 0.3f);
    p.metallic = metallic;
    p.roughness = roughness;
    p.transmission = transmission;
    p.specular = specular;
    return p;
}

TEST(Bsdf, SamplingEvaluationAndDensityAgree) {
    const glm::vec3 n(0, 0, 1);
    for (float metallic : {0.0f, 0.5f, 1.0f})
        for (float roughness : {0.3f, 0.6f, 1.0f})
            for (float transmission : {0.0f, 0.7f})
                for (float c : {0.3f, 0.9f}) {
                    SCOPED_TRACE(testing::Message()
                                 << "metallic " << metallic << " roughness " << roughness
                                 << " transmission " << transmission << " cos " << c);
                    const Bsdf bsdf(params(metallic, roughness, transmission), n, direction(c));
                    const Albedo a = albedo(bsdf);
                    EXPECT_NEAR(a.pdf_integral, a.accepted, 0.04);  // MC error of peaked lobes.
                    EXPECT_GT(a.accepted, 0.4);
                    for (int k = 0; k < 3; ++k) {
                        EXPECT_NEAR(a.sampled[k], a.uniform[k], 0.03f * a.uniform[k] + 2e-3f);
                        EXPECT_LE(a.sampled[k], 1.01f);
                    }
                }
}

TEST(Bsdf, SampleReportsItsOwnEvaluationAndDensity) {
    const Bsdf bsdf(params(0.3f, 0.5f, 0.4f), glm::vec3(0, 0, 1), direction(0.6f));
    Rng rng(1, 2, 3, 4);
    for (int i = 0; i < 1000; ++i) {
        const auto bs = bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()});
        if (!bs) continue;
        EXPECT_FALSE(bs->delta);
        EXPECT_NEAR(bs->pdf, bsdf.pdf(bs->wi), 1e-4f * bs->pdf);
        const glm::vec3 expected = bsdf.eval(bs->wi) / bs->pdf;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(bs->weight[k], expected[k], 1e-4f * expected[k]);
    }
}

TEST(Bsdf, WhiteRoughMetalKeepsItsEnergyThroughMultipleScattering) {
    // Single-scattering GGX loses up to ~40% at roughness 1; with the multiple-scattering lobe
    // the white metal must not.
    for (float roughness : {0.25f, 0.5f, 0.75f, 1.0f})
        for (float c : {0.2f, 0.5f, 1.0f}) {
            ShadingParams p = params(1.0f, roughness);
            p.base_color = glm::vec3(1.0f);
            const Albedo a = albedo(Bsdf(p, {0, 0, 1}, direction(c)), 200000);
            EXPECT_NEAR(a.sampled.x, 1.0f, 0.015f) << "roughness " << roughness << " cos " << c;
            EXPECT_LT(ggx::directional_albedo(c, roughness * roughness),
                      roughness > 0.5f ? 0.95f : 1.0f);
        }
}

TEST(Bsdf, LambertianAndMirrorLimits) {
    ShadingParams diffuse = params(0.0f, 1.0f, 0.0f, 0.0f);  // specular 0: pure Lambert.
    const Bsdf lambert(diffuse, {0, 0, 1}, direction(0.4f));
    const glm::vec3 wi = direction(0.7f, 2.0f);
    const glm::vec3 f = lambert.eval(wi);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(f[k], diffuse.base_color[k] * 0.7f / float(M_PI), 1e-6f);
    EXPECT_NEAR(lambert.pdf(wi), 0.7f / float(M_PI), 1e-6f);

    ShadingParams mirror = params(1.0f, 0.0f);
    mirror.base_color = glm::vec3(1.0f);
    const glm::vec3 wo = direction(0.5f, 1.0f);
    const Bsdf m(mirror, {0, 0, 1}, wo);
    EXPECT_TRUE(m.only_delta_lobes());
    const auto bs = m.sample(0.5f, {0.3f, 0.3f});
    ASSERT_TRUE(bs);
    EXPECT_TRUE(bs->delta);
    EXPECT_NEAR(glm::length(bs->wi - glm::vec3(-wo.x, -wo.y, wo.z)), 0.0f, 1e-6f);
    EXPECT_EQ(bs->weight, glm::vec3(1.0f));
    EXPECT_EQ(m.eval(bs->wi), glm::vec3(0.0f));  // A delta lobe is invisible to light sampling.
}

TEST(Bsdf, AnOpaqueMaterialNeverReadsTheGlassLobeItDoesNotHave) {
    // MetalRoughBsdf keeps a volume's glass lobe in an optional that other materials leave
    // empty. Built in storage full of NaN bytes, as a stack slot may be, an opaque material must
    // still reflect: reading the empty lobe once turned whole surfaces black at random.
    alignas(MetalRoughBsdf) unsigned char storage[sizeof(MetalRoughBsdf)];
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i + sizeof(float) <= sizeof(storage); i += sizeof(float))
        std::memcpy(storage + i, &nan, sizeof(float));
    for (float specular : {0.0f, 1.0f}) {
        const ShadingParams p = params(0.0f, 0.7f, 0.0f, specular);
        const MetalRoughBsdf* bsdf = new (storage) MetalRoughBsdf(p, {0, 0, 1}, direction(0.6f));
        EXPECT_FALSE(bsdf->is_black()) << specular;
        EXPECT_GT(bsdf->albedo_estimate(), 0.1f) << specular;
        EXPECT_GT(bsdf->eval(direction(0.8f, 2.0f)).g, 0.0f) << specular;
        bsdf->~MetalRoughBsdf();
    }
}

TEST(Bsdf, DiffuseOnlyShortcutMatchesTheFullEvaluation) {
    // Specular 0 takes the Lambert-only path; a specular weight too small to matter takes the
    // full one. They must agree, with and without diffuse transmission.
    for (float dt : {0.0f, 0.4f}) {
        ShadingParams lambert = params(0.0f, 0.6f, 0.0f, 0.0f);
        lambert.diffuse_transmission = dt;
        lambert.diffuse_transmission_color = glm::vec3(0.2f, 0.9f, 0.5f);
        ShadingParams full = lambert;
        full.specular = 1e-7f;
        for (float c : {0.15f, 0.6f, 1.0f}) {
            const Bsdf a(lambert, {0, 0, 1}, direction(c)), b(full, {0, 0, 1}, direction(c));
            for (float ci : {-0.8f, -0.3f, 0.2f, 0.9f}) {
                const glm::vec3 wi = direction(ci, 2.0f);
                for (int k = 0; k < 3; ++k)
                    EXPECT_NEAR(a.eval(wi)[k], b.eval(wi)[k], 1e-6f) << dt << " " << c << " " << ci;
                EXPECT_NEAR(a.pdf(wi), b.pdf(wi), 1e-6f) << dt << " " << c << " " << ci;
            }
            for (float u : {0.1f, 0.5f, 0.95f}) {
                const auto sa = a.sample(u, {0.3f, 0.7f}), sb = b.sample(u, {0.3f, 0.7f});
                ASSERT_EQ(sa.has_value(), sb.has_value());
                if (!sa) continue;
                EXPECT_NEAR(glm::length(sa->wi - sb->wi), 0.0f, 1e-6f);
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(sa->weight[k], sb->weight[k], 1e-5f);
            }
        }
    }
}

TEST(Bsdf, DielectricFollowsTheSpecificationsFresnelMix) {
    // Appendix B written out independently: (1 - F) diffuse + F D V with the spec's
    // height-correlated V, for wo = wi mirrored (h = n, so VdotH = NdotV).
    const float roughness = 0.5f, alpha = roughness * roughness;
    const glm::vec3 wo = direction(0.8f, 0.0f), wi = direction(0.8f, float(M_PI));
    ShadingParams p = params(0.0f, roughness);
    const Bsdf bsdf(p, {0, 0, 1}, wo);
    const float c = 0.8f, f0 = 0.04f;
    const float F = f0 + (1 - f0) * std::pow(1 - c, 5.0f);
    const float a2 = alpha * alpha;
    const float D = 1.0f / (float(M_PI) * a2);  // At NdotH = 1.
    const float V = 0.5f / (c * std::sqrt(c * c * (1 - a2) + a2) * 2.0f);
    // Kulla and Conty's multiple scattering, written out from the paper: E_avg = 2 int E mu dmu
    // (here by a fine midpoint rule over the albedo table), Schlick's F_avg = f0 + (1 - f0) / 21,
    // F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)), f_ms = (1 - E)^2 / (pi (1 - E_avg)) F_ms
    // for mu_o = mu_i = c; glint takes it out of the base's share as well as F.
    double e_avg = 0.0;
    constexpr int steps = 4096;
    for (int i = 0; i < steps; ++i) {
        const float mu = (float(i) + 0.5f) / steps;
        e_avg += 2.0 * ggx::directional_albedo(mu, alpha) * mu / steps;
    }
    const float E = ggx::directional_albedo(c, alpha);
    const float f_avg = f0 + (1 - f0) / 21.0f;
    const float f_ms = f_avg * f_avg * float(e_avg) / (1 - f_avg * (1 - float(e_avg)));
    const float ms = (1 - E) * (1 - E) / (1 - float(e_avg));
    EXPECT_GT(ms * f_ms, 1e-5f);  // Large enough for the comparison below to see it.
    for (int k = 0; k < 3; ++k) {
        const float expected = ((1 - F - f_ms * ms) * p.base_color[k] / float(M_PI) + F * D * V +
                                f_ms * ms / float(M_PI)) *
                               c;
        EXPECT_NEAR(bsdf.eval(wi)[k], expected, 2e-6f);
    }
}

TEST(Bsdf, ReflectionIsReciprocal) {
    // f(wo, wi) = f(wi, wo): eval() / |cos theta_i| must not change when the directions swap.
    Rng rng(9, 8, 7, 6);
    for (float metallic : {0.0f, 0.5f, 1.0f})
        for (float roughness : {0.3f, 0.7f, 1.0f})
            for (int i = 0; i < 50; ++i) {
                const glm::vec3 a =
                    direction(0.05f + 0.95f * rng.next_float(), 6.3f * rng.next_float());
                const glm::vec3 b =
                    direction(0.05f + 0.95f * rng.next_float(), 6.3f * rng.next_float());
                const ShadingParams p = params(metallic, roughness);
                const glm::vec3 fab = Bsdf(p, {0, 0, 1}, a).eval(b) / b.z;
                const glm::vec3 fba = Bsdf(p, {0, 0, 1}, b).eval(a) / a.z;
                for (int k = 0; k < 3; ++k)
                    ASSERT_NEAR(fab[k], fba[k], 1e-4f * fab[k] + 1e-6f)
                        << "metallic " << metallic << " roughness " << roughness << " cos " << a.z
                        << ", " << b.z;
            }
}

TEST(Bsdf, ThinTransmissionPassesLightThroughTinted) {
    ShadingParams glass = params(0.0f, 0.0f, 1.0f);
    glass.base_color = glm::vec3(1.0f, 0.5f, 0.25f);
    const glm::vec3 wo = direction(1.0f);
    const Bsdf bsdf(glass, {0, 0, 1}, wo);
    Rng rng(3, 3, 3, 3);
    glm::dvec3 through(0.0), reflected(0.0);
    for (int i = 0; i < 10000; ++i) {
        const auto bs = bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()});
        ASSERT_TRUE(bs);
        (bs->wi.z < 0 ? through : reflected) += glm::dvec3(bs->weight) / 10000.0;
    }
    // Straight through loses the 4% reflected at normal incidence, tinted by the base colour.
    EXPECT_NEAR(through.x, 0.96, 0.01);
    EXPECT_NEAR(through.y, 0.48, 0.01);
    EXPECT_NEAR(reflected.x, 0.04, 0.01);
}

}  // namespace
}  // namespace glint
