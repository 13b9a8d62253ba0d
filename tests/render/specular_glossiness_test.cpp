// The KHR_materials_pbrSpecularGlossiness conversion (render/specular_glossiness.h) against
// hand-computed values: the dielectric's F0 must come out as the extension's specular colour.

#include "render/specular_glossiness.h"

#include <gtest/gtest.h>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

namespace glint {
namespace {

constexpr float tol = 1e-6f;

::testing::AssertionResult near(const glm::vec3& a, const glm::vec3& b, float t = tol) {
    if (glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(t))))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                         << b.x << ", " << b.y << ", " << b.z << ")";
}

/// The F0 glint's dielectric derives from the parameters, as Bsdf::Bsdf does.
glm::vec3 dielectric_f0(const ShadingParams& p) {
    const float r = (p.ior - 1.0f) / (p.ior + 1.0f);
    return glm::min(r * r * p.specular_color, 1.0f);
}

ShadingParams with_diffuse(glm::vec3 diffuse) {
    ShadingParams p;
    p.base_color = diffuse;
    return p;
}

TEST(SpecularGlossiness, GreyFourPercentIsTheDefaultDielectric) {
    const ShadingParams p =
        from_specular_glossiness(with_diffuse({0.8f, 0.6f, 0.4f}), glm::vec3(0.04f), 0.5f);
    EXPECT_EQ(p.metallic, 0.0f);
    EXPECT_FLOAT_EQ(p.roughness, 0.5f);  // alpha = (1 - 0.5)^2 = roughness^2.
    EXPECT_EQ(p.ior, 1.5f);
    EXPECT_EQ(p.specular, 1.0f);
    EXPECT_TRUE(near(p.specular_color, glm::vec3(1.0f), 1e-5f));
    EXPECT_TRUE(near(dielectric_f0(p), glm::vec3(0.04f)));
    EXPECT_TRUE(near(p.base_color, glm::vec3(0.8f, 0.6f, 0.4f) * 0.96f));
}

TEST(SpecularGlossiness, ColouredSpecularKeepsItsF0AndTakesTheMaximumFromTheDiffuse) {
    const ShadingParams p =
        from_specular_glossiness(with_diffuse({0.5f, 0.5f, 0.5f}), {1.0f, 0.5f, 0.2f}, 0.9f);
    EXPECT_TRUE(near(p.base_color, glm::vec3(0.0f)));  // 1 - max(specular) = 0.
    EXPECT_TRUE(near(dielectric_f0(p), {1.0f, 0.5f, 0.2f}));
    EXPECT_TRUE(near(p.specular_color, {25.0f, 12.5f, 5.0f}, 1e-4f));
    EXPECT_NEAR(p.roughness, 0.1f, tol);

    const ShadingParams q =
        from_specular_glossiness(with_diffuse({1.0f, 0.5f, 0.25f}), {0.1f, 0.2f, 0.3f}, 0.0f);
    EXPECT_TRUE(near(q.base_color, glm::vec3(0.7f, 0.35f, 0.175f)));
    EXPECT_TRUE(near(dielectric_f0(q), {0.1f, 0.2f, 0.3f}));
    EXPECT_EQ(q.roughness, 1.0f);
}

TEST(SpecularGlossiness, GlossinessOneIsAMirrorAndInputsAreClampedToTheirRange) {
    EXPECT_EQ(
        from_specular_glossiness(with_diffuse(glm::vec3(1.0f)), glm::vec3(0.04f), 1.0f).roughness,
        0.0f);
    // Texels times factors cannot leave [0, 1] in a valid file; a broken one is clamped.
    const ShadingParams p =
        from_specular_glossiness(with_diffuse(glm::vec3(1.0f)), {2.0f, -1.0f, 0.5f}, -3.0f);
    EXPECT_EQ(p.roughness, 1.0f);
    EXPECT_TRUE(near(p.base_color, glm::vec3(0.0f)));
    EXPECT_TRUE(near(dielectric_f0(p), {1.0f, 0.0f, 0.5f}));
}

TEST(SpecularGlossiness, LeavesEverythingElseAsItWas) {
    ShadingParams in = with_diffuse(glm::vec3(0.5f));
    in.alpha = 0.25f;
    in.emission = {1.0f, 2.0f, 3.0f};
    in.occlusion = 0.5f;
    in.transmission = 0.75f;
    in.normal = {0.0f, 1.0f, 0.0f};
    const ShadingParams out = from_specular_glossiness(in, glm::vec3(0.04f), 0.5f);
    EXPECT_EQ(out.alpha, in.alpha);
    EXPECT_EQ(out.emission, in.emission);
    EXPECT_EQ(out.occlusion, in.occlusion);
    EXPECT_EQ(out.transmission, in.transmission);
    EXPECT_EQ(out.normal, in.normal);
    EXPECT_EQ(out.thin_walled, in.thin_walled);
    EXPECT_EQ(out.unlit, in.unlit);
}

}  // namespace
}  // namespace glint
