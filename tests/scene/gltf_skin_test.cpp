// Skins: joint matrices blended by every weight set, on positions, normals and winding.

#include <cmath>
#include <string>

#include "gltf_test_helpers.h"

namespace glint {
namespace {

constexpr float tol = 1e-5f;
const float half_sqrt2 = std::sqrt(0.5f);

/// The column of tests/data/make_fixtures.py's skinned_document(), bent with `w` of the middle
/// row on joint 1: rows y=0 and y=2 follow joints 0 and 1 alone, so vertex 4 (0,2,0) and 5
/// (1,2,0) turn 90 degrees about (0,1,0), whatever the mesh node's translation (100,0,0) says.
void expect_bent_column(const Scene& s, float w, const glm::vec3& middle_right,
                        const glm::vec3& middle_normal) {
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 6u);
    EXPECT_TRUE(near(s.positions[0], glm::vec3(0, 0, 0), tol));
    EXPECT_TRUE(near(s.positions[1], glm::vec3(1, 0, 0), tol));
    // (0,1,0) lies on joint 1's pivot, so every blend leaves it there.
    EXPECT_TRUE(near(s.positions[2], glm::vec3(0, 1, 0), tol)) << "w " << w;
    EXPECT_TRUE(near(s.positions[3], middle_right, tol));
    EXPECT_TRUE(near(s.positions[4], glm::vec3(-1, 1, 0), tol));
    EXPECT_TRUE(near(s.positions[5], glm::vec3(-1, 2, 0), tol));
    EXPECT_TRUE(near(s.normals[0], glm::vec3(1, 0, 0), tol));
    EXPECT_TRUE(near(s.normals[3], middle_normal, tol));
    EXPECT_TRUE(near(s.normals[5], glm::vec3(0, 1, 0), tol));
}

TEST(GltfSkin, TwoJointsBendTheColumn) {
    // Middle row: 0.5 I + 0.5 J1, a 45-degree turn scaled by 1/sqrt 2 about (0,1,0): (1,1,0)
    // goes to 0.5 (1,1,0) + 0.5 (0,2,0); the normal (1,0,0), by the inverse transpose, to the
    // unit vector at 45 degrees.
    for (const char* name : {"skin_float_weights.gltf", "skin_u16_joints.gltf"}) {
        SCOPED_TRACE(name);
        const Scene s = load(name);
        EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
        expect_bent_column(s, 0.5f, {0.5f, 1.5f, 0}, {half_sqrt2, half_sqrt2, 0});
    }
}

TEST(GltfSkin, JointsOutsideTheSceneStillMoveTheMesh) {
    // glTF makes joints nodes, not necessarily of the rendered scene: their world transforms
    // come from their own parents.
    const Scene s = load("skin_joints_outside_scene.gltf");
    EXPECT_EQ(s.stats.nodes, 1u);
    expect_bent_column(s, 0.5f, {0.5f, 1.5f, 0}, {half_sqrt2, half_sqrt2, 0});
}

TEST(GltfSkin, NormalizedByteWeights) {
    // 51/255 = 0.2 on joint 0, 204/255 = 0.8 on joint 1: (1,1,0) -> 0.2 (1,1,0) + 0.8 (0,2,0);
    // the normal turns by atan2(0.8, 0.2), to (0.2, 0.8) / |(0.2, 0.8)|.
    const Scene s = load("skin_u8_weights.gltf");
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    expect_bent_column(s, 0.8f, {0.2f, 1.8f, 0}, glm::normalize(glm::vec3(0.2f, 0.8f, 0)));
}

TEST(GltfSkin, TwoWeightSetsBlendAsOne) {
    const Scene s = load("skin_two_sets.gltf");
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    expect_bent_column(s, 0.5f, {0.5f, 1.5f, 0}, {half_sqrt2, half_sqrt2, 0});
}

TEST(GltfSkin, UnnormalizedWeightsAreNormalizedWithOneWarning) {
    // The middle row's weights (0.25, 0.25) sum to 0.5: scaled to (0.5, 0.5).
    const Scene s = load("skin_unnormalized.gltf");
    ASSERT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
    EXPECT_EQ(s.warnings[0], fixture("skin_unnormalized.gltf").string() +
                                 ": mesh 0 'column': the skin weights of 2 vertices do not sum "
                                 "to 1; normalized");
    expect_bent_column(s, 0.5f, {0.5f, 1.5f, 0}, {half_sqrt2, half_sqrt2, 0});
}

TEST(GltfSkin, MirroredJointKeepsWindingAndNormals) {
    // Joint 1 scales x by -1 and holds every vertex (no inverseBindMatrices: identity): x is
    // negated, the normals (1,0,0) turn to (-1,0,0), and the corners are swapped so that each
    // triangle still faces +Z, as its unmirrored self did.
    const Scene s = load("skin_mirrored.gltf");
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 6u);
    EXPECT_TRUE(near(s.positions[1], glm::vec3(-1, 0, 0), tol));
    EXPECT_TRUE(near(s.positions[5], glm::vec3(-1, 2, 0), tol));
    for (const glm::vec3& n : s.normals) EXPECT_TRUE(near(n, glm::vec3(-1, 0, 0), tol));
    ASSERT_EQ(s.triangles.size(), 4u);
    for (std::size_t i = 0; i < s.triangles.size(); ++i)
        EXPECT_TRUE(near(geometric_normal(s, i), glm::vec3(0, 0, 1), tol)) << "triangle " << i;
}

TEST(GltfSkin, MorphTargetsComeBeforeTheSkin) {
    // Target 0 moves by (1,0,0), then the joint turns 90 degrees about Z: vertex 0 ends at
    // (0,1,0) (skinning first would leave it at (1,0,0)).
    const Scene s = load("morph_then_skin.gltf");
    ASSERT_EQ(s.positions.size(), 3u);
    EXPECT_TRUE(near(s.positions[0], glm::vec3(0, 1, 0), tol));
    EXPECT_TRUE(near(s.positions[1], glm::vec3(0, 2, 0), tol));
    EXPECT_TRUE(near(s.positions[2], glm::vec3(-1, 1, 0), tol));
    EXPECT_TRUE(near(s.normals[0], glm::vec3(0, 0, 1), tol));
}

TEST(GltfSkin, InfoCountsSkinnedPrimitives) {
    const Scene s = load("skin_two_sets.gltf");
    ASSERT_EQ(s.stats.poses.size(), 1u);
    EXPECT_EQ(s.stats.poses[0].mesh, "mesh 0 'column'");
    EXPECT_EQ(s.stats.poses[0].weight_sets, 2u);
    EXPECT_EQ(s.stats.poses[0].morph_targets, 0u);
    EXPECT_TRUE(s.stats.poses[0].skinned);
}

TEST(GltfSkin, BadSkinsAreRefused) {
    expect_bad_input("skin_joint_past_list.gltf",
                     "mesh 0 'column' primitive 0: vertex 5 has JOINTS_0 joint 2, past skin 0's "
                     "2 joints");
    expect_bad_input("skin_inverse_bind_count.gltf",
                     "skin 0: inverseBindMatrices has 1 matrices for 2 joints");
    expect_bad_input("skin_joint_not_node.gltf", "skin 0: joint 1 is node 7, which does not exist");
    expect_bad_input("skin_weight_nan.gltf",
                     "mesh 0 'column' primitive 0: WEIGHTS_0 of vertex 2 is not finite");
    expect_bad_input("skin_joint_not_integer.gltf",
                     "mesh 0 'column' primitive 0: JOINTS_0 of vertex 3 is 1.5, which is not a "
                     "joint index");
    expect_bad_input("skin_weights_count.gltf",
                     "mesh 0 'column' primitive 0: WEIGHTS_0 has 5 values but POSITION has 6");
}

}  // namespace
}  // namespace glint
