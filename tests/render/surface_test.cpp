#include "render/surface.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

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

}  // namespace
}  // namespace glint
