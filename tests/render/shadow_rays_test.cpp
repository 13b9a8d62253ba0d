// Shadow rays through smooth thin walls: exactly what each wall's straight-on delta lobe lets
// through, and nothing through anything else.
#include "render/shadow_rays.h"

#include <gtest/gtest.h>

#include "accel/bvh.h"
#include "scene_test_helpers.h"

namespace glint {
namespace {

/// Square walls facing +z at the given heights, one material each, 2 x 2 about the z axis.
Scene walls(const std::vector<std::pair<float, Material>>& layers) {
    Scene s;
    s.source = "walls";
    for (std::size_t k = 0; k < layers.size(); ++k) {
        const float z = layers[k].first;
        const uint32_t first = uint32_t(s.positions.size());
        for (const glm::vec2 c :
             {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            s.positions.push_back({c.x, c.y, z});
            s.normals.push_back({0, 0, 1});
        }
        s.triangles.push_back({first, first + 1, first + 2});
        s.triangles.push_back({first, first + 2, first + 3});
        s.triangle_materials.insert(s.triangle_materials.end(), 2, uint32_t(k));
        s.materials.push_back(layers[k].second);
    }
    finish_test_scene(s);
    return s;
}

Material pane(float roughness, glm::vec3 tint) {
    Material m;
    m.metallic_factor = 0.0f;
    m.roughness_factor = roughness;
    m.transmission_factor = 1.0f;
    m.base_color_factor = glm::vec4(tint, 1.0f);
    m.double_sided = true;
    return m;
}

glm::vec3 through(const Scene& scene, const Ray& ray) {
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    Rng rng(1, 2, 3, 4);
    return ShadowRays(tracer).transmittance(ray, &rng);
}

TEST(ShadowRays, PassThroughSmoothThinWallsByTheirStraightTransmittance) {
    // At normal incidence a white-F0 (ior 1.5) wall reflects f0 = 0.04 and lets 0.96 of its base
    // colour through: two walls, (0.96 tint)^2 per channel, from either side.
    const glm::vec3 a(1.0f, 0.5f, 0.25f), b(0.5f, 1.0f, 1.0f);
    const Scene scene = walls({{1.0f, pane(0.0f, a)}, {2.0f, pane(0.0f, b)}});
    for (const float dir : {1.0f, -1.0f}) {
        const Ray ray{{0.1f, 0.2f, dir > 0 ? 0.0f : 3.0f}, {0.0f, 0.0f, dir}, 0.0f, 3.0f};
        const glm::vec3 t = through(scene, ray);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(t[k], 0.96f * a[k] * 0.96f * b[k], 1e-5f) << k;
    }
    // A segment that ends between the walls crosses only the first.
    const glm::vec3 one = through(scene, Ray{{0, 0, 0}, {0, 0, 1}, 0.0f, 1.5f});
    EXPECT_NEAR(one.g, 0.96f * a.g, 1e-5f);
}

TEST(ShadowRays, StopAtRoughOrOpaqueWalls) {
    const Ray ray{{0.1f, 0.2f, 0.0f}, {0.0f, 0.0f, 1.0f}, 0.0f, 3.0f};
    Material opaque;
    opaque.metallic_factor = 0.0f;
    EXPECT_EQ(through(walls({{1.0f, pane(0.0f, glm::vec3(1))}, {2.0f, opaque}}), ray),
              glm::vec3(0.0f));
    EXPECT_EQ(through(walls({{1.0f, pane(0.3f, glm::vec3(1))}}), ray), glm::vec3(0.0f));
    // Without any thin transmissive material the one any-hit query answers: 1 or 0.
    EXPECT_EQ(through(walls({{1.0f, opaque}}), Ray{{0, 0, 0}, {0, 0, -1}}), glm::vec3(1.0f));
}

}  // namespace
}  // namespace glint
