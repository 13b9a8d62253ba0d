// KHR_materials_diffuse_transmission: the Lambertian lobe split between the two sides.
#include <gtest/gtest.h>

#include "bsdf_test_helpers.h"

namespace glint {
namespace {

ShadingParams translucent(float diffuse_transmission, float specular) {
    ShadingParams p;
    p.metallic = 0.0f;
    p.roughness = 0.5f;
    p.specular = specular;
    p.base_color = {0.8f, 0.6f, 0.4f};
    p.diffuse_transmission = diffuse_transmission;
    p.diffuse_transmission_color = {0.2f, 0.9f, 0.5f};
    return p;
}

/// The mean sample weight of directions above the surface and below it.
std::pair<glm::vec3, glm::vec3> split_albedo(const Bsdf& bsdf) {
    Rng rng(5, 4, 3, 2);
    glm::dvec3 up(0.0), down(0.0);
    constexpr int n = 200000;
    for (int i = 0; i < n; ++i)
        if (auto bs = bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()}))
            (bs->wi.z > 0.0f ? up : down) += glm::dvec3(bs->weight) / double(n);
    return {glm::vec3(up), glm::vec3(down)};
}

TEST(DiffuseTransmission, SplitsTheLambertianLobeBetweenTheSides) {
    // Without a specular layer (specular 0) the base is mix(Lambert(base colour), Lambert below
    // (diffuse transmission colour), factor): its albedo above and below is exact.
    const ShadingParams p = translucent(0.3f, 0.0f);
    const Bsdf bsdf(p, {0, 0, 1}, direction(0.6f));
    const auto [up, down] = split_albedo(bsdf);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(up[k], 0.7f * p.base_color[k], 0.01f) << k;
        EXPECT_NEAR(down[k], 0.3f * p.diffuse_transmission_color[k], 0.01f) << k;
    }
    // Transmitted light leaves below as Lambert's law has it: f cos = colour cos / pi.
    const glm::vec3 below = -direction(0.5f, 2.0f);
    const glm::vec3 f = bsdf.eval(below);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(f[k], 0.3f * p.diffuse_transmission_color[k] * 0.5f / pi, 1e-5f);
}

TEST(DiffuseTransmission, SamplesWhatItEvaluatesUnderTheSpecularLayer) {
    for (float factor : {0.0f, 0.5f, 1.0f})
        for (float c : {0.9f, 0.3f}) {
            SCOPED_TRACE(testing::Message() << "factor " << factor << " cos " << c);
            const Bsdf bsdf(translucent(factor, 1.0f), {0, 0, 1}, direction(c));
            expect_sampling_agrees(bsdf, 1.0f);
        }
}

TEST(DiffuseTransmission, FullyTransmittingLeafReflectsOnlyItsSpecularLayer) {
    const Bsdf bsdf(translucent(1.0f, 1.0f), {0, 0, 1}, direction(0.7f));
    const auto [up, down] = split_albedo(bsdf);
    // Above: only the GGX specular layer, the same for every channel (a white F0).
    EXPECT_NEAR(up.r, up.b, 1e-3f);
    EXPECT_LT(up.g, 0.1f);
    EXPECT_GT(down.g, 0.8f);
    EXPECT_LT(down.r, 0.25f);
}

}  // namespace
}  // namespace glint
