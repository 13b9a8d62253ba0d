#include "render/surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

namespace glint {
namespace {

Scene one_triangle(const glm::vec3& n0, const glm::vec3& n1, const glm::vec3& n2) {
    Scene s;
    s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    s.normals = {glm::normalize(n0), glm::normalize(n1), glm::normalize(n2)};
    s.texcoords0 = {{0, 0}, {1, 0}, {0, 1}};
    s.texcoords1 = s.texcoords0;
    s.colors.assign(3, glm::vec4(1));
    s.triangles = {{0, 1, 2}};
    s.triangle_materials = {0};
    s.materials.resize(1);
    return s;
}

TEST(Surface, InterpolatesAttributesAndKnowsItsSide) {
    const Scene s = one_triangle({0, 0, 1}, {0, 0, 1}, {0, 0, 1});
    const Ray ray{{0.25f, 0.5f, 1}, {0, 0, -1}};
    const SurfacePoint p = surface_at(s, ray, Hit{1.0f, 0.25f, 0.5f, 0});
    EXPECT_FLOAT_EQ(p.position.x, 0.25f);
    EXPECT_FLOAT_EQ(p.position.y, 0.5f);
    EXPECT_FLOAT_EQ(p.texcoords[0].x, 0.25f);
    EXPECT_FLOAT_EQ(p.texcoords[0].y, 0.5f);
    EXPECT_EQ(p.geometric_normal, glm::vec3(0, 0, 1));
    EXPECT_TRUE(p.front_face);
    // Flat normals: the shadow-ray start is the hit point itself.
    EXPECT_EQ(p.shading_position, p.position);
    const SurfacePoint back =
        surface_at(s, Ray{{0.25f, 0.5f, -1}, {0, 0, 1}}, Hit{1.0f, 0.25f, 0.5f, 0});
    EXPECT_FALSE(back.front_face);
}

TEST(Surface, ShadowRaysStartOnTheSmoothSurfaceNotTheFacet) {
    // Normals tilted outwards, as on a coarse sphere: the facet's interior lies below the
    // vertices' tangent planes, so the start point is lifted above the facet (+Z).
    const Scene s = one_triangle({-1, -1, 2}, {1, 0, 2}, {0, 1, 2});
    const SurfacePoint p =
        surface_at(s, Ray{{0.3f, 0.3f, 1}, {0, 0, -1}}, Hit{1.0f, 0.3f, 0.3f, 0});
    EXPECT_GT(p.shading_position.z, 0.01f);
    EXPECT_LT(p.shading_position.z, 0.5f);
    // At a corner the point lies on that corner's plane: no lift.
    const SurfacePoint c = surface_at(s, Ray{{1, 0, 1}, {0, 0, -1}}, Hit{1.0f, 1.0f, 0.0f, 0});
    EXPECT_NEAR(c.shading_position.z, 0.0f, 1e-6f);
}

TEST(Surface, TangentIsInterpolatedAndOrthogonalToTheShadingNormal) {
    Scene s = one_triangle({1, 0, 2}, {1, 0, 2}, {1, 0, 2});
    s.tangents = {{1, 0, 0, -1}, {1, 0, 0, -1}, {0, 1, 0, -1}};
    const Ray down{{0.25f, 0.25f, 1}, {0, 0, -1}};
    const SurfacePoint p = surface_at(s, down, Hit{1.0f, 0.25f, 0.5f, 0});
    const glm::vec3 t(p.tangent);
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(t, p.shading_normal), 0.0f, 1e-6f);
    // Half (1, 0, 0) and half (0, 1, 0), then the part along n = (1, 0, 2) / sqrt 5 removed.
    const glm::vec3 mixed(0.5f, 0.5f, 0), n = glm::normalize(glm::vec3(1, 0, 2));
    EXPECT_LT(glm::distance(t, glm::normalize(mixed - n * glm::dot(n, mixed))), 1e-6f);
    EXPECT_EQ(p.tangent.w, -1.0f);

    // Vertex normals against the winding: the shading normal is flipped onto the geometric
    // side and the sign with it, so that the bitangent cross(n, t) w keeps its direction.
    Scene inverted = one_triangle({0, 0, -1}, {0, 0, -1}, {0, 0, -1});
    inverted.tangents.assign(3, glm::vec4(1, 0, 0, 1));
    const SurfacePoint q = surface_at(inverted, down, Hit{1.0f, 0.25f, 0.25f, 0});
    EXPECT_EQ(q.shading_normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(q.tangent, glm::vec4(1, 0, 0, -1));
    const glm::vec3 bitangent = glm::cross(q.shading_normal, glm::vec3(q.tangent)) * q.tangent.w;
    EXPECT_EQ(bitangent, glm::cross(glm::vec3(0, 0, -1), glm::vec3(1, 0, 0)));
}

TEST(Surface, MissingOrDegenerateTangentsFallBackToAnOrthonormalOne) {
    Scene s = one_triangle({0, 1, 1}, {0, 1, 1}, {0, 1, 1});
    const Ray down{{0.25f, 0.25f, 1}, {0, 0, -1}};
    for (const std::vector<glm::vec4>& tangents :
         {std::vector<glm::vec4>{},                                   // Hand-built scene.
          std::vector<glm::vec4>(3, glm::vec4(0, 0, 0, 1)),           // No normal map.
          std::vector<glm::vec4>(3, glm::vec4(0, 0.5f, 0.5f, 1))}) {  // Along the normal.
        s.tangents = tangents;
        const SurfacePoint p = surface_at(s, down, Hit{1.0f, 0.25f, 0.25f, 0});
        EXPECT_NEAR(glm::length(glm::vec3(p.tangent)), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::vec3(p.tangent), p.shading_normal), 0.0f, 1e-6f);
        EXPECT_EQ(p.tangent.w, 1.0f);
    }
}

/// The mirror direction's height above the surface, for wo about n.
float mirror_height(const glm::vec3& ng, const glm::vec3& n, const glm::vec3& wo) {
    return glm::dot(2.0f * glm::dot(wo, n) * n - wo, ng);
}

TEST(Surface, ShadingNormalsAreTurnedOnlyAsFarAsTheMirrorDirectionNeeds) {
    const glm::vec3 ng(0, 0, 1);
    // A normal whose mirror direction is well above the surface is kept, bit for bit.
    const glm::vec3 tilted = glm::normalize(glm::vec3(0.3f, 0.1f, 1.0f));
    const glm::vec3 overhead = glm::normalize(glm::vec3(-0.2f, 0.1f, 1.0f));
    EXPECT_EQ(valid_reflection_normal(ng, tilted, overhead), tilted);
    // Tilted away from a grazing viewer: the mirror direction would point into the surface.
    const glm::vec3 steep = glm::normalize(glm::vec3(0.8f, 0.0f, 0.6f));
    const glm::vec3 grazing = glm::normalize(glm::vec3(-0.95f, 0.2f, 0.25f));
    ASSERT_LT(mirror_height(ng, steep, grazing), 0.0f);
    const glm::vec3 n = valid_reflection_normal(ng, steep, grazing);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    EXPECT_NEAR(mirror_height(ng, n, grazing), 0.01f, 1e-4f);  // Just reaches the threshold...
    EXPECT_NEAR(n.y, 0.0f, 1e-6f);                             // ...keeping the azimuth...
    EXPECT_GT(n.x, 0.0f);
    EXPECT_LT(n.z, 1.0f - 1e-3f);  // ...and not all the way to the geometric normal.
    // Any normal and viewer above the surface: the result's mirror direction is above it, and
    // the result is never further from ng than ns was.
    uint32_t state = 12345u;
    auto uniform = [&state] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / float(1u << 24);
    };
    for (int i = 0; i < 20000; ++i) {
        auto upper = [&](float min_z) {
            const float z = min_z + (1.0f - min_z) * uniform(), phi = 6.2831853f * uniform();
            const float r = std::sqrt(1.0f - z * z);
            return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
        };
        const glm::vec3 ns = upper(0.01f), wo = upper(0.001f);
        const glm::vec3 m = valid_reflection_normal(ng, ns, wo);
        const float threshold = std::min(0.9f * wo.z, 0.01f);
        ASSERT_GE(mirror_height(ng, m, wo), threshold - 2e-4f) << i;
        ASSERT_GE(m.z, ns.z - 1e-5f) << i;
    }
}

}  // namespace
}  // namespace glint
