// Morph targets: displacements weighted by the node's weights, else the mesh's.

#include <cmath>

#include "gltf_test_helpers.h"

namespace glint {
namespace {

constexpr float tol = 1e-6f;

TEST(GltfMorph, MeshWeightsAndNodeWeights) {
    // Target 0 lifts by (0,0,1); target 1 (sparse) moves vertex 2 by (0,2,0) and adds (1,0,0)
    // to the normals. Node 0 takes the mesh's weights (0.5, 0.25), node 1 its own (1, 0).
    const Scene s = load("morph_weights.gltf");
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 6u);
    EXPECT_TRUE(near(s.positions[0], glm::vec3(0, 0, 0.5f), tol));
    EXPECT_TRUE(near(s.positions[1], glm::vec3(1, 0, 0.5f), tol));
    EXPECT_TRUE(near(s.positions[2], glm::vec3(0, 1.5f, 0.5f), tol));
    // (0,0,1) + 0.25 (1,0,0), re-normalized.
    const glm::vec3 tilted = glm::vec3(0.25f, 0, 1) / std::sqrt(1.0625f);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(s.normals[i], tilted, tol));
    EXPECT_TRUE(near(s.positions[3], glm::vec3(10, 0, 1), tol));
    EXPECT_TRUE(near(s.positions[4], glm::vec3(11, 0, 1), tol));
    EXPECT_TRUE(near(s.positions[5], glm::vec3(10, 1, 1), tol));
    for (int i = 3; i < 6; ++i) EXPECT_TRUE(near(s.normals[i], glm::vec3(0, 0, 1), tol));
    ASSERT_EQ(s.stats.poses.size(), 1u);
    EXPECT_EQ(s.stats.poses[0].morph_targets, 2u);
    EXPECT_FALSE(s.stats.poses[0].skinned);
}

TEST(GltfMorph, BadMorphsAreRefused) {
    expect_bad_input("morph_weights_count.gltf",
                     "node 0: mesh 0's weights have 1 values, and its primitives have 2 morph "
                     "targets");
    expect_bad_input("morph_target_count.gltf",
                     "mesh 0 primitive 0: morph target 0: POSITION has 2 values for 3 vertices");
}

}  // namespace
}  // namespace glint
