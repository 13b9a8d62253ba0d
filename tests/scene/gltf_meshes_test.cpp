// Primitives decoded into triangles (src/scene/gltf_meshes.cpp): non-indexed lists, strips and
// fans, flat normals where the file has none, tangents, skipped points and lines. Non-finite and
// degenerate triangles, which must also render cleanly, are in tests/render/loaded_scene_test.cpp.
// Fixtures in tests/data/gltf/ (regenerate them with tests/data/make_fixtures.py).

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <vector>

#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

// --- Topologies -------------------------------------------------------------------------------

TEST(GltfLoader, NonIndexedTriangles) {
    const Scene s = load("no_indices.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 6u);
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(s.triangles[1], glm::uvec3(3, 4, 5));
    EXPECT_TRUE(near(s.positions[3], glm::vec3(2, 0, 0)));
    EXPECT_TRUE(near(s.positions[4], glm::vec3(3, 0, 0)));
    EXPECT_TRUE(near(s.positions[5], glm::vec3(2, 1, 0)));
}

TEST(GltfLoader, TriangleStripKeepsWinding) {
    const Scene s = load("strip.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 5u);
    ASSERT_EQ(s.triangles.size(), 3u);
    // glTF 3.7.2.1: triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}).
    EXPECT_TRUE(same_cycle(s.triangles[0], {0, 1, 2})) << ::testing::PrintToString(s.triangles[0]);
    EXPECT_TRUE(same_cycle(s.triangles[1], {1, 3, 2})) << ::testing::PrintToString(s.triangles[1]);
    EXPECT_TRUE(same_cycle(s.triangles[2], {2, 3, 4})) << ::testing::PrintToString(s.triangles[2]);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_TRUE(near(geometric_normal(s, i), glm::vec3(0, 0, 1))) << "triangle " << i;
}

TEST(GltfLoader, TriangleFan) {
    const Scene s = load("fan.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 5u);
    ASSERT_EQ(s.triangles.size(), 3u);
    // glTF 3.7.2.1: triangle i is (v_{i+1}, v_{i+2}, v_0).
    EXPECT_TRUE(same_cycle(s.triangles[0], {1, 2, 0})) << ::testing::PrintToString(s.triangles[0]);
    EXPECT_TRUE(same_cycle(s.triangles[1], {2, 3, 0})) << ::testing::PrintToString(s.triangles[1]);
    EXPECT_TRUE(same_cycle(s.triangles[2], {3, 4, 0})) << ::testing::PrintToString(s.triangles[2]);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_TRUE(near(geometric_normal(s, i), glm::vec3(0, 0, 1))) << "triangle " << i;
}

// --- Normals, tangents, skipped primitives ----------------------------------------------------

TEST(GltfLoader, FlatNormalsWhenNormalsMissing) {
    const Scene s = load("no_normals.gltf");
    expect_consistent(s);
    // Unwelded: three vertices per triangle, attributes copied along.
    ASSERT_EQ(s.positions.size(), 6u);
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(s.triangles[1], glm::uvec3(3, 4, 5));
    const std::vector<glm::vec3> pos = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0},
                                        {0, 0, 0}, {1, 1, 0}, {0, 1, 2}};  // Node scales z by 2.
    const std::vector<glm::vec2> uv = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 6; ++i) {
        EXPECT_TRUE(near(s.positions[i], pos[i])) << i;
        EXPECT_TRUE(near(s.texcoords0[i], uv[i])) << i;
    }
    // Face normals of the world-space triangles: (0,0,1), and (2,-2,1)/3 for the lifted one
    // (computing it before the z scale would give (1,-1,1)/sqrt(3) instead).
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(near(s.normals[i], glm::vec3(0, 0, 1))) << i;
        EXPECT_TRUE(near(s.normals[3 + i], glm::vec3(2, -2, 1) / 3.0f)) << 3 + i;
    }
}

TEST(GltfLoader, PointsAndLinesSkippedWithWarnings) {
    const Scene s = load("points_lines.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.positions.size(), 3u);
    EXPECT_TRUE(near(geometric_normal(s, 0), glm::vec3(0, 0, 1)));
    EXPECT_EQ(s.stats.primitives, 1u);
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_TRUE(contains(s.warnings[0], "points_lines.gltf")) << s.warnings[0];
    EXPECT_TRUE(contains(s.warnings[0], "primitive 0")) << s.warnings[0];
    EXPECT_TRUE(contains(s.warnings[0], "POINTS")) << s.warnings[0];
    EXPECT_TRUE(contains(s.warnings[1], "primitive 1")) << s.warnings[1];
    EXPECT_TRUE(contains(s.warnings[1], "LINES")) << s.warnings[1];
}

TEST(GltfLoader, TangentsFromTheFileOrGeneratedAndTransformed) {
    const Scene s = load("normal_map.gltf");
    expect_consistent(s);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.tangents.size(), s.positions.size());
    ASSERT_EQ(s.triangle_uv_density.size(), s.triangles.size());
    // Vertices in node order: plain, rotated, mirrored, given, given_mirrored (4 each), then
    // flat_stretched (6, unwelded), then below, set_by_transform and rotated_map (4 each).
    ASSERT_EQ(s.positions.size(), 5 * 4 + 6 + 3 * 4u);
    auto tangents = [&](std::size_t first, std::size_t count, glm::vec4 expected) {
        for (std::size_t i = first; i < first + count; ++i)
            EXPECT_TRUE(near(s.tangents[i], expected, 1e-6f)) << "vertex " << i;
    };
    // Generated: u runs along +X and v down the image (-Y), so the bitangent cross(n, t) = +Y
    // points up the image: w = +1, as MikkTSpace exporters write for an upright image.
    tangents(0, 4, {1, 0, 0, 1});
    tangents(4, 4, {0, 1, 0, 1});     // A quarter turn about Z turns the tangent with it.
    tangents(8, 4, {-1, 0, 0, -1});   // Mirrored in X: tangent mirrored, handedness flipped.
    tangents(12, 4, {0, 1, 0, 1});    // TANGENT as given.
    tangents(16, 4, {0, -1, 0, -1});  // Given, mirrored in Y.
    tangents(20, 6, {1, 0, 0, 1});    // No normals: face normals, tangents per face.
    tangents(26, 4, {1, 0, 0, 1});
    tangents(30, 4, {1, 0, 0, 1});  // From TEXCOORD_1, named by KHR_texture_transform.
    // A quarter turn of the map's UVs: u' = v runs along -Y, v' = -u along -X.
    tangents(34, 4, {0, -1, 0, 1});
    // The UV density: the unit quad maps to the unit square, the stretched one to half of it
    // per unit of area.
    EXPECT_NEAR(s.triangle_uv_density[0].x, 1.0f, 1e-6f);
    EXPECT_NEAR(s.triangle_uv_density[10].x, std::sqrt(0.5f), 1e-6f);
    // TEXCOORD_1 is absent, so it repeats TEXCOORD_0.
    EXPECT_NEAR(s.triangle_uv_density[0].y, 1.0f, 1e-6f);

    // Without a normal map no tangents are made: surface_at picks one.
    const Scene plain = load("materials.gltf");
    ASSERT_EQ(plain.tangents.size(), plain.positions.size());
    for (const glm::vec4& t : plain.tangents) EXPECT_EQ(t, glm::vec4(0, 0, 0, 1));
}

// --- Broken files -----------------------------------------------------------------------------

TEST(GltfLoaderErrors, IndexPastVertexCount) {
    expect_load_error("bad/index_out_of_range.gltf", "index 3 exceeds vertex count 3");
}

// --- Bad-input corpus: indices and geometry that cannot be rendered as is ---

TEST(GltfBadInput, IndexPastVertexCount) {
    expect_bad_input("index_past_vertex_count.gltf",
                     "accessor 2: index 3 exceeds vertex count 3 (mesh 0 primitive 0)");
}

}  // namespace
}  // namespace glint
