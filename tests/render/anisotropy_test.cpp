#include "render/anisotropy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "render/microfacet.h"

namespace glint {
namespace {

void expect_near(const glm::vec2& a, const glm::vec2& b, float tolerance = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
}

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-6f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Anisotropy, WithoutATextureTheDirectionIsTheTangent) {
    const Anisotropy a = anisotropy(0.6f, 0.0f, default_anisotropy_texel);
    EXPECT_FLOAT_EQ(a.strength, 0.6f);
    EXPECT_EQ(a.direction, glm::vec2(1.0f, 0.0f));
}

TEST(Anisotropy, RotationTurnsCounterClockwiseFromTheTangent) {
    expect_near(anisotropy(1.0f, 0.5f * pi, default_anisotropy_texel).direction, {0.0f, 1.0f});
    expect_near(anisotropy(1.0f, pi, default_anisotropy_texel).direction, {-1.0f, 0.0f});
    // The sample spec value 1.57 is a hair short of a right angle.
    const glm::vec2 d = anisotropy(1.0f, 1.57f, default_anisotropy_texel).direction;
    EXPECT_NEAR(d.x, std::cos(1.57f), 1e-6f);
    EXPECT_NEAR(d.y, 1.0f, 1e-6f);
}

TEST(Anisotropy, TheTextureGivesDirectionAndStrength) {
    // Red and green map [0, 1] to [-1, 1]: (0.5, 1) is the bitangent; blue scales the factor.
    const Anisotropy up = anisotropy(0.8f, 0.0f, {0.5f, 1.0f, 0.25f});
    expect_near(up.direction, {0.0f, 1.0f});
    EXPECT_FLOAT_EQ(up.strength, 0.2f);
    // Texture and rotation add: 10 degrees in the texel and 20 by the factor make 30, as in
    // Khronos' AnisotropyRotationTest. The texel's length does not matter.
    const float ten = 10.0f * pi / 180.0f, twenty = 2.0f * ten, thirty = 3.0f * ten;
    const glm::vec3 texel(0.5f + 0.3f * std::cos(ten), 0.5f + 0.3f * std::sin(ten), 1.0f);
    expect_near(anisotropy(1.0f, twenty, texel).direction, {std::cos(thirty), std::sin(thirty)});
    // Out-of-range factors are clamped to [0, 1].
    EXPECT_EQ(anisotropy(3.0f, 0.0f, default_anisotropy_texel).strength, 1.0f);
    EXPECT_EQ(anisotropy(-1.0f, 0.0f, default_anisotropy_texel).strength, 0.0f);
}

TEST(Anisotropy, ACentredTexelReadsAsTheRotatedTangent) {
    const Anisotropy a = anisotropy(1.0f, 0.5f * pi, {0.5f, 0.5f, 1.0f});
    expect_near(a.direction, {0.0f, 1.0f});
    EXPECT_FALSE(std::isnan(a.direction.x));
}

TEST(Anisotropy, StrengthStretchesTheRoughnessAlongTheDirection) {
    // Strength 0 is the isotropic alpha exactly, strength 1 a width of exactly 1 along.
    for (const float alpha : {1e-3f, 0.04f, 0.25f, 1.0f}) {
        const AnisotropicRoughness r0 = anisotropic_roughness(alpha, 0.0f);
        EXPECT_EQ(r0.along, alpha);
        EXPECT_EQ(r0.across, alpha);
        const AnisotropicRoughness r1 = anisotropic_roughness(alpha, 1.0f);
        EXPECT_EQ(r1.along, 1.0f);
        EXPECT_EQ(r1.across, alpha);
    }
    // mix(0.04, 1, 0.5^2) = 0.04 * 0.75 + 0.25.
    EXPECT_FLOAT_EQ(anisotropic_roughness(0.04f, 0.5f).along, 0.28f);
    // Roughness 1 has nothing left to stretch (AnisotropyStrengthTest's last column).
    EXPECT_EQ(anisotropic_roughness(1.0f, 0.7f).along, 1.0f);
}

TEST(Anisotropy, StrengthZeroShadesAsIsotropicGgx) {
    const float alpha = 0.3f;
    const AnisotropicRoughness r = anisotropic_roughness(alpha, 0.0f);
    const glm::vec3 wo = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    const glm::vec3 h = glm::normalize(glm::vec3(-0.1f, 0.2f, 0.9f));
    EXPECT_EQ(ggx::distribution(h, {r.along, r.across}), ggx::distribution(h, alpha));
    EXPECT_EQ(ggx::pdf_visible_normal(wo, h, {r.along, r.across}),
              ggx::pdf_visible_normal(wo, h, alpha));
    EXPECT_EQ(ggx::sample_visible_normal(wo, {r.along, r.across}, {0.3f, 0.7f}),
              ggx::sample_visible_normal(wo, alpha, {0.3f, 0.7f}));
}

TEST(Anisotropy, DirectionInWorldSpaceFollowsTheTangentFrame) {
    const glm::vec3 t(0.0f, 0.0f, 1.0f), b(1.0f, 0.0f, 0.0f), n(0.0f, 1.0f, 0.0f);
    expect_near(anisotropy_direction({1.0f, 0.0f}, t, b, n), t);
    // A rotation of pi/2 turns the direction onto the bitangent.
    const glm::vec2 turned = anisotropy(1.0f, 0.5f * pi, default_anisotropy_texel).direction;
    expect_near(anisotropy_direction(turned, t, b, n), b);
    // A mirrored bitangent (tangent w = -1) mirrors the direction with it.
    expect_near(anisotropy_direction({0.6f, 0.8f}, t, -b, n), glm::vec3(-0.8f, 0.0f, 0.6f));
}

TEST(Anisotropy, DirectionIsMadeOrthogonalToATiltedNormal) {
    // A normal map tilts n towards the tangent: the direction is projected onto n's plane.
    const glm::vec3 t(1.0f, 0.0f, 0.0f), b(0.0f, 1.0f, 0.0f);
    const glm::vec3 n = glm::normalize(glm::vec3(0.6f, 0.0f, 0.8f));
    const glm::vec3 d = anisotropy_direction({1.0f, 0.0f}, t, b, n);
    EXPECT_NEAR(glm::dot(d, n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
    expect_near(d, glm::vec3(0.8f, 0.0f, -0.6f));
    // n along the direction leaves no tangential part; any unit tangent of n comes back.
    const glm::vec3 e = anisotropy_direction({1.0f, 0.0f}, t, b, t);
    EXPECT_NEAR(glm::dot(e, t), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(e), 1.0f, 1e-6f);
}

TEST(Anisotropy, FrameHasTheDirectionAsItsFirstAxis) {
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, -0.3f, 0.9f));
    const glm::vec3 d =
        anisotropy_direction({0.6f, 0.8f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, n);
    const Frame f = anisotropic_frame(n, d);
    expect_near(f.to_local(d), {1.0f, 0.0f, 0.0f});
    expect_near(f.to_local(n), {0.0f, 0.0f, 1.0f});
    expect_near(glm::cross(f.t, f.b), f.n);  // Right-handed, like Frame(n).
    const glm::vec3 w = glm::normalize(glm::vec3(-0.4f, 0.5f, 0.3f));
    expect_near(f.to_world(f.to_local(w)), w);
}

}  // namespace
}  // namespace glint
