#include "render/surface.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace glint
