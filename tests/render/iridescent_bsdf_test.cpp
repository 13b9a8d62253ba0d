// KHR_materials_iridescence in the metallic-roughness BSDF: no film is the plain BSDF bit for
// bit, a film of thickness 0 is invisible, and a real film colours the specular reflection
// while sampling, density and evaluation still agree.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render/bsdf.h"
#include "render/bsdf_test_helpers.h"
#include "render/rng.h"

namespace glint {
namespace {

const glm::vec3 up(0, 0, 1);

ShadingParams filmed(float metallic, float iridescence, float thickness) {
    ShadingParams p;
    p.base_color = glm::vec3(0.2f, 0.3f, 0.8f);
    p.metallic = metallic;
    p.roughness = 0.4f;
    p.iridescence = iridescence;
    p.iridescence_ior = 1.3f;
    p.iridescence_thickness = thickness;
    return p;
}

void expect_same(const Bsdf& a, const Bsdf& b, float tolerance) {
    Rng rng(2, 7, 1, 8);
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 wi = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        const glm::vec3 fa = a.eval(wi), fb = b.eval(wi);
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(fa[k], fb[k], tolerance * fa[k] + 1e-9f);
        ASSERT_NEAR(a.pdf(wi), b.pdf(wi), tolerance * a.pdf(wi) + 1e-9f);
    }
}

TEST(IridescentBsdf, WeightZeroIsThePlainBsdfBitForBit) {
    const glm::vec3 wo = direction(0.6f);
    for (float metallic : {0.0f, 1.0f})
        expect_same(Bsdf(filmed(metallic, 0.0f, 300.0f), up, wo),
                    Bsdf(filmed(metallic, 0.0f, 0.0f), up, wo), 0.0f);
}

TEST(IridescentBsdf, AFilmOfThicknessZeroIsInvisible) {
    const glm::vec3 wo = direction(0.6f);
    for (float metallic : {0.0f, 1.0f})
        expect_same(Bsdf(filmed(metallic, 1.0f, 0.0f), up, wo),
                    Bsdf(filmed(metallic, 0.0f, 0.0f), up, wo), 1e-5f);
}

TEST(IridescentBsdf, AFilmColoursTheReflection) {
    // Mirror configuration, where the specular lobe dominates: films of 250 and 400 nm tint
    // the reflection differently from each other and from the plain dielectric's grey.
    const glm::vec3 wo = direction(0.8f, 0.0f), wi = direction(0.8f, 3.14159265f);
    ShadingParams plain = filmed(0.0f, 0.0f, 0.0f);
    plain.base_color = glm::vec3(0.0f);  // Only the specular layer.
    ShadingParams a = plain, b = plain;
    a.iridescence = b.iridescence = 1.0f;
    a.iridescence_thickness = 250.0f;
    b.iridescence_thickness = 400.0f;
    const glm::vec3 f0 = Bsdf(plain, up, wo).eval(wi), fa = Bsdf(a, up, wo).eval(wi),
                    fb = Bsdf(b, up, wo).eval(wi);
    EXPECT_NEAR(f0.r, f0.b, 1e-6f * f0.r);  // A plain dielectric reflects grey.
    const auto hue = [](glm::vec3 f) { return glm::normalize(f); };
    EXPECT_GT(glm::length(hue(fa) - hue(f0)), 0.05f);
    EXPECT_GT(glm::length(hue(fb) - hue(f0)), 0.05f);
    EXPECT_GT(glm::length(hue(fa) - hue(fb)), 0.05f);
}

TEST(IridescentBsdf, SamplingEvaluationAndDensityAgree) {
    for (float metallic : {0.0f, 1.0f})
        for (float thickness : {200.0f, 550.0f})
            for (float c : {0.3f, 0.9f}) {
                SCOPED_TRACE(testing::Message() << "metallic " << metallic << " thickness "
                                                << thickness << " cos " << c);
                expect_sampling_agrees(Bsdf(filmed(metallic, 1.0f, thickness), up, direction(c)),
                                       1.01f);
            }
}

}  // namespace
}  // namespace glint
