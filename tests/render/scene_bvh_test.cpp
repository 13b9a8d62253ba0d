// The scene's accelerator: the order its triangles are built in decides which of two coincident
// surfaces a ray meets, and hits still come back by the scene's own triangle numbers.
#include "render/scene_bvh.h"

#include <gtest/gtest.h>

#include "accel/wide_bvh.h"
#include "scene_test_helpers.h"

namespace glint {
namespace {

/// A glass volume's base (triangle 0) lying in the plane of an opaque floor (triangle 1), and
/// a second floor triangle (2): as in a file that lists the glass first.
Scene glass_on_a_floor() {
    Scene s;
    s.positions = {{-1, 0, -1}, {1, 0, -1}, {0, 0, 1},   // The glass's base, facing down.
                   {-3, 0, -3}, {3, 0, -3}, {0, 0, 3},   // The floor, facing up.
                   {-3, 0, 3},  {3, 0, 3},  {0, 0, 5}};  // More floor.
    s.normals = {{0, -1, 0}, {0, -1, 0}, {0, -1, 0}, {0, 1, 0}, {0, 1, 0},
                 {0, 1, 0},  {0, 1, 0},  {0, 1, 0},  {0, 1, 0}};
    s.triangles = {{0, 1, 2}, {3, 5, 4}, {6, 8, 7}};
    Material glass;
    glass.transmission_factor = 1.0f;
    glass.thickness_factor = 1.0f;
    s.materials = {glass, Material{}};
    s.triangle_materials = {0, 1, 1};
    finish_test_scene(s);
    return s;
}

TEST(SceneBvh, BuildsTheTrianglesOfVolumesLast) {
    const Scene s = glass_on_a_floor();
    EXPECT_EQ(volumes_last(s, s.materials), (std::vector<uint32_t>{1, 2, 0}));
    Scene opaque = s;
    opaque.materials[0].thickness_factor = 0.0f;                  // A thin wall is not a volume.
    EXPECT_TRUE(volumes_last(opaque, opaque.materials).empty());  // Its own order.
}

TEST(SceneBvh, ARayFromInsideAVolumeMeetsTheFloorItRestsOn) {
    // Going down from inside the glass, the ray meets the base and the floor at the same t.
    // Were the tie the glass's, the ray would leave the glass there and start past the floor.
    const Scene s = glass_on_a_floor();
    const Ray down{{0.1f, 0.5f, 0.0f}, {0, -1, 0}};
    const std::optional<Hit> plain = WideBvh(geometry_triangles(s)).intersect(down);
    ASSERT_TRUE(plain);
    EXPECT_EQ(plain->prim, 0u) << "the file's order alone gives the tie to the glass";
    SceneBvh bvh({}, BvhUpdate::automatic);
    const std::optional<Hit> hit = bvh.update(s).intersect(down);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->prim, 1u);
    EXPECT_EQ(hit->t, plain->t);
    // Elsewhere hits are reported by the scene's own numbers.
    const std::optional<Hit> far = bvh.update(s).intersect(Ray{{0.0f, 1.0f, 4.0f}, {0, -1, 0}});
    ASSERT_TRUE(far);
    EXPECT_EQ(far->prim, 2u);
}

TEST(SceneBvh, ARaySkipsTheTriangleItLeavesByTheScenesNumbers) {
    // The tree is built in another order (floor 1, floor 2, glass 0): the skipped triangle is
    // named by the scene's number all the same.
    const Scene s = glass_on_a_floor();
    SceneBvh bvh({}, BvhUpdate::automatic);
    const Accelerator& accel = bvh.update(s);
    Ray down{{0.1f, 0.5f, 0.0f}, {0, -1, 0}};
    down.skip_prim = 1;  // The floor: the glass's base, at the same t, is next.
    std::optional<Hit> hit = accel.intersect(down);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->prim, 0u);
    EXPECT_TRUE(accel.occluded(down));
    down.skip_prim = 0;  // The glass: the floor is met as without a skip.
    hit = accel.intersect(down);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->prim, 1u);
    down.skip_prim = 2;  // The other floor triangle, not on this ray.
    hit = accel.intersect(down);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->prim, 1u);
}

TEST(SceneBvh, ANewOrderBuildsANewTree) {
    // A material that stops being a volume (an animation) changes the order; a refit, which
    // keeps the order, would then report the wrong triangles.
    Scene s = glass_on_a_floor();
    SceneBvh bvh({}, BvhUpdate::refit);
    const Ray down{{0.1f, 0.5f, 0.0f}, {0, -1, 0}};
    EXPECT_EQ(bvh.update(s).intersect(down)->prim, 1u);
    s.materials[0].thickness_factor = 0.0f;
    EXPECT_EQ(bvh.update(s).intersect(down)->prim, 0u);
    EXPECT_EQ(bvh.builds(), 2);
    EXPECT_EQ(bvh.update(s).intersect(Ray{{0.0f, 1.0f, 4.0f}, {0, -1, 0}})->prim, 2u);
    EXPECT_EQ(bvh.refits(), 1);
}

}  // namespace
}  // namespace glint
