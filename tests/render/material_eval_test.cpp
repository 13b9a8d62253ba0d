// shading_params on the loader fixtures: every texture slot decoded as glTF defines it, normal
// mapping through rotated and mirrored nodes, and the texture level of detail.

#include "render/material_eval.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <glm/geometric.hpp>
#include <string>

#include "scene/gltf_loader.h"

namespace glint {
namespace {

Scene load(const std::string& name) {
    return load_gltf(std::filesystem::path(GLINT_SOURCE_DIR) / "tests/data/gltf" / name);
}

/// The surface point at barycentrics (b1, b2) of triangle `prim`, seen from above (+Z).
SurfacePoint hit(const Scene& s, uint32_t prim, float b1, float b2) {
    const Triangle t = s.triangle(prim);
    const glm::vec3 p = (1 - b1 - b2) * t.p0 + b1 * t.p1 + b2 * t.p2;
    return surface_at(s, Ray{p + glm::vec3(0, 0, 1), {0, 0, -1}}, Hit{1.0f, b1, b2, prim});
}

::testing::AssertionResult near(const glm::vec3& a, const glm::vec3& b, float tol) {
    if (glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tol))))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                         << b.x << ", " << b.y << ", " << b.z << ")";
}

float srgb_to_linear(int byte) {
    const float c = byte / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

TEST(ShadingParams, EveryTextureSlot) {
    const Scene s = load("material_extensions.gltf");
    // Corner 0 of triangle 0 reads texel (0, 0) = (51, 102, 153, 204) / 255 through TEXCOORD_0;
    // the normal map reads texel (1, 1) = 128 / 255 through TEXCOORD_1.
    const ShadingParams p = shading_params(s, hit(s, 0, 0, 0));
    EXPECT_NEAR(p.metallic, 0.5f * 0.6f, 1e-6f);                    // metallicFactor x B.
    EXPECT_NEAR(p.roughness, 0.8f * 0.4f, 1e-6f);                   // roughnessFactor x G.
    EXPECT_NEAR(p.occlusion, 1.0f + 0.25f * (0.2f - 1.0f), 1e-6f);  // 1 + strength (R - 1).
    EXPECT_FLOAT_EQ(p.ior, 1.33f);
    EXPECT_NEAR(p.specular, 0.5f * 0.8f, 1e-6f);  // specularFactor x A.
    EXPECT_TRUE(near(p.specular_color,
                     glm::vec3(1, 0.5f, 0.25f) *
                         glm::vec3(srgb_to_linear(51), srgb_to_linear(102), srgb_to_linear(153)),
                     1e-5f));
    EXPECT_NEAR(p.transmission, 0.75f * 0.2f, 1e-6f);  // transmissionFactor x R.
    EXPECT_FALSE(p.thin_walled);
    EXPECT_TRUE(near(p.base_color, glm::vec3(1), 0));
    EXPECT_FLOAT_EQ(p.alpha, 1.0f);
    // (2 x 128/255 - 1) x (0.5, 0.5, 1): nearly flat, tilted equally along T and B.
    const float c = 2 * 128 / 255.0f - 1;
    const glm::vec3 local = glm::normalize(glm::vec3(0.5f * c, 0.5f * c, c));
    EXPECT_NEAR(glm::dot(p.normal, glm::vec3(0, 0, 1)), local.z, 1e-5f);
    EXPECT_NEAR(glm::length(p.normal), 1.0f, 1e-6f);

    const ShadingParams thin = shading_params(s, hit(s, 1, 0, 0));
    EXPECT_FLOAT_EQ(thin.transmission, 1.0f);
    EXPECT_TRUE(thin.thin_walled);
    EXPECT_FLOAT_EQ(thin.ior, 1.5f);
    EXPECT_FLOAT_EQ(thin.specular, 1.0f);
    EXPECT_TRUE(near(thin.specular_color, glm::vec3(1), 0));
    EXPECT_FLOAT_EQ(thin.occlusion, 1.0f);
    EXPECT_FLOAT_EQ(thin.metallic, 1.0f);
    EXPECT_FLOAT_EQ(thin.roughness, 1.0f);
    EXPECT_TRUE(near(thin.normal, glm::vec3(0, 0, 1), 0));  // No normal map.
}

/// The fixture's tilted texel in tangent space: (2 tex - 1) x (0.8, 0.8, 1).
glm::vec3 tilted_texel() {
    return (2.0f * glm::vec3(204, 166, 230) / 255.0f - 1.0f) * glm::vec3(0.8f, 0.8f, 1.0f);
}

TEST(ShadingParams, NormalMapUnderRotatedAndMirroredNodes) {
    const Scene s = load("normal_map.gltf");
    const glm::vec3 c = tilted_texel();
    // Generated tangents: T = +X, B = +Y in the mesh; given TANGENT: T = +Y, B = -X.
    const glm::vec3 generated = glm::normalize(c);
    const glm::vec3 given = glm::normalize(glm::vec3(-c.y, c.x, c.z));
    struct Case {
        const char* node;
        uint32_t triangle;
        glm::vec3 expected;  // The mesh-space mapped normal carried through the node.
    };
    for (const Case& k : {
             Case{"plain", 0, generated},
             Case{"rotated", 2, {-generated.y, generated.x, generated.z}},
             Case{"mirrored", 4, {-generated.x, generated.y, generated.z}},
             Case{"given", 6, given},
             Case{"given_mirrored", 8, {given.x, -given.y, given.z}},
             // Stretched 2x along X: T, B and N keep their directions.
             Case{"flat_stretched", 10, generated},
             // The map's UVs turned a quarter: T = -Y, B = +X.
             Case{"rotated_map", 16, glm::normalize(glm::vec3(c.y, -c.x, c.z))},
         }) {
        for (const glm::vec2 b : {glm::vec2(0.25f, 0.25f), glm::vec2(0.6f, 0.1f)}) {
            const SurfacePoint sp = hit(s, k.triangle, b.x, b.y);
            ASSERT_TRUE(sp.front_face) << k.node;
            EXPECT_TRUE(near(shading_params(s, sp).normal, k.expected, 2e-6f)) << k.node;
        }
    }
}

TEST(ShadingParams, MappedNormalStaysAboveTheSurface) {
    // The texel (255, 128, 0) at scale 2 points below the surface, towards +X: the normal is
    // bent back to just above the tangent plane, still leaning towards +X.
    const Scene s = load("normal_map.gltf");
    const glm::vec3 n = shading_params(s, hit(s, 12, 0.25f, 0.25f)).normal;
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    EXPECT_GT(n.z, 0.0f);
    EXPECT_LT(n.z, 0.02f);
    EXPECT_GT(n.x, 0.99f);
}

TEST(ShadingParams, TextureLevelFromTheFootprint) {
    // The 8x8 checkerboard on the unit quad: 8 texels per world unit. At (b1, b2) =
    // (0.25, 0.4375) triangle 0 reads the centre of texel (5, 4), which is white.
    const Scene s = load("checker.gltf");
    const SurfacePoint mip = hit(s, 0, 0.25f, 0.4375f);
    const SurfacePoint level0 = hit(s, 2, 0.25f, 0.4375f);
    ASSERT_NEAR(mip.texcoords[0].x, 5.5f / 8, 1e-6f);
    ASSERT_NEAR(mip.texcoords[0].y, 4.5f / 8, 1e-6f);
    EXPECT_NEAR(mip.uv_density.x, 1.0f, 1e-6f);
    auto grey = [&](const SurfacePoint& sp, float footprint) {
        return shading_params(s, sp, footprint).base_color.g;
    };
    EXPECT_FLOAT_EQ(grey(mip, 0.0f), 1.0f);       // The texel itself.
    EXPECT_FLOAT_EQ(grey(mip, 1.0f / 8), 1.0f);   // One texel wide: still level 0.
    EXPECT_NEAR(grey(mip, 0.25f), 0.5f, 1e-6f);   // Level 1: every 2x2 block averages to 0.5.
    EXPECT_NEAR(grey(mip, 100.0f), 0.5f, 1e-6f);  // Far past the 1x1 level: its average.
    // Between level 0 and 1: a blend of the (bilinear) texel and the average.
    const float between = grey(mip, std::sqrt(2.0f) / 8);
    EXPECT_GT(between, 0.5f);
    EXPECT_LT(between, 1.0f);
    // minFilter LINEAR has no mipmaps: level 0 at any footprint.
    EXPECT_FLOAT_EQ(grey(level0, 100.0f), 1.0f);
    EXPECT_FLOAT_EQ(base_color(s, mip, 100.0f).g, grey(mip, 100.0f));
}

}  // namespace
}  // namespace glint
