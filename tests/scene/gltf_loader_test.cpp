// The loader's own part (src/scene/gltf_loader.cpp): the node graph and its transforms, cameras,
// punctual lights, scene selection and required extensions. Fixtures in tests/data/gltf/
// (regenerate them with tests/data/make_fixtures.py).

#include "scene/gltf_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

// --- Node transforms ----------------------------------------------------------------------------

TEST(GltfLoader, MatrixEqualsTrsAndHierarchyComposes) {
    const Scene s = load("matrix_vs_trs.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 9u);
    ASSERT_EQ(s.triangles.size(), 3u);
    // T(1,2,3) * Rz(90) * S(2,3,1) applied to (0,0,0), (1,0,0), (0,1,0).
    const std::vector<glm::vec3> placed = {{1, 2, 3}, {1, 4, 3}, {-2, 2, 3}};
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(near(s.positions[i], placed[i])) << "matrix node, vertex " << i;
        EXPECT_TRUE(near(s.positions[3 + i], placed[i])) << "TRS node, vertex " << i;
        EXPECT_TRUE(near(s.normals[i], glm::vec3(0, 0, 1)));
        EXPECT_TRUE(near(s.normals[3 + i], glm::vec3(0, 0, 1)));
    }
    // Parent T(10,0,0) * S(2) over child T(0,1,0) * Rx(90).
    const std::vector<glm::vec3> child = {{10, 2, 0}, {12, 2, 0}, {10, 2, 2}};
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(near(s.positions[6 + i], child[i])) << "child node, vertex " << i;
        EXPECT_TRUE(near(s.normals[6 + i], glm::vec3(0, -1, 0)));
    }
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(s.triangles[1], glm::uvec3(3, 4, 5));
    EXPECT_EQ(s.triangles[2], glm::uvec3(6, 7, 8));
    // One mesh, decoded once, instanced three times.
    EXPECT_EQ(s.stats.nodes, 4u);
    EXPECT_EQ(s.stats.meshes, 1u);
    EXPECT_EQ(s.stats.primitives, 1u);
    EXPECT_EQ(s.stats.instances, 3u);
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(-2, 2, 0)));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(12, 4, 3)));
}

TEST(GltfLoader, GpuInstancingStoresTheMeshOnceAndDrawsItAtEachInstanceTransform) {
    // Node 0 under a parent T(0,0,5) draws the unit triangle at T(1,0,0), Rz(90) (a quantized
    // ROTATION) and T(0,3,0) S(2), and not at its own transform; node 1 draws it once at
    // T(0,0,-5), flattened into the scene's own triangles.
    const Scene s = load("gpu_instancing.gltf");
    expect_consistent(s);
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    ASSERT_EQ(s.triangles.size(), 1u);
    ASSERT_EQ(s.instanced_meshes.size(), 1u);
    ASSERT_EQ(s.instanced_meshes[0].triangles.size(), 1u);
    ASSERT_EQ(s.instances.size(), 3u);
    EXPECT_EQ(drawn_triangles(s), 4u);
    // The mesh is kept in its own space: the unit triangle.
    const Triangle local = s.instanced_meshes[0].triangle(0);
    EXPECT_TRUE(near(local.p1, glm::vec3(1, 0, 0)) && near(local.p2, glm::vec3(0, 1, 0)));
    // Flattened, node 1's triangle comes first, then the instances in order.
    const Scene f = flattened(s);
    expect_consistent(f);
    ASSERT_EQ(f.triangles.size(), 4u);
    EXPECT_TRUE(f.instances.empty());
    const std::vector<std::vector<glm::vec3>> placed = {{{0, 0, -5}, {1, 0, -5}, {0, 1, -5}},
                                                        {{1, 0, 5}, {2, 0, 5}, {1, 1, 5}},
                                                        {{0, 0, 5}, {0, 1, 5}, {-1, 0, 5}},
                                                        {{0, 3, 5}, {2, 3, 5}, {0, 5, 5}}};
    for (std::size_t t = 0; t < 4; ++t) {
        const Triangle tri = f.triangle(t);
        EXPECT_TRUE(near(tri.p0, placed[t][0], 1e-4f)) << "triangle " << t;
        EXPECT_TRUE(near(tri.p1, placed[t][1], 1e-4f)) << "triangle " << t;
        EXPECT_TRUE(near(tri.p2, placed[t][2], 1e-4f)) << "triangle " << t;
        EXPECT_TRUE(near(geometric_normal(f, t), glm::vec3(0, 0, 1), 1e-4f)) << t;
    }
    // The bounds hold every instance.
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(-1, 0, -5), 1e-4f));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(2, 5, 5), 1e-4f));
    EXPECT_EQ(s.stats.meshes, 1u);
    EXPECT_EQ(s.stats.primitives, 1u);
    EXPECT_EQ(s.stats.instances, 4u);
}

TEST(GltfLoader, GpuInstancesAtNonFinitePlacesAreSkippedWithOneWarning) {
    const Scene s = load("instancing_non_finite.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.instances.size(), 1u);
    EXPECT_TRUE(near(glm::vec3(s.instances[0].to_world[3]), glm::vec3(1, 0, 0)));
    ASSERT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
    EXPECT_TRUE(contains(s.warnings[0],
                         "node 0: EXT_mesh_gpu_instancing: 2 of 3 instances with "
                         "a NaN or infinite TRANSLATION or SCALE skipped"))
        << s.warnings[0];
}

TEST(GltfBadInput, GpuInstancing) {
    expect_bad_input("instancing_counts_differ.gltf",
                     "node 0: EXT_mesh_gpu_instancing: ROTATION has 1 instances, not 2 as the "
                     "attributes before it");
    expect_bad_input("instancing_zero_rotation.gltf",
                     "node 0: EXT_mesh_gpu_instancing: instance 1: ROTATION has zero or "
                     "non-finite length");
}

TEST(GltfLoader, InstancingKeepsOneCopyOfTheMesh) {
    // 2^20 copies of 12288 vertices, which flattened would be 12.9 billion, more than 32-bit
    // indices reach; and 12288 copies, 11 GiB flattened. Both load within 512 MiB.
    LoadOptions small;
    small.memory_budget = std::size_t(512) << 20;
    for (const auto& [name, copies] : {std::pair{"instancing_million_copies.gltf", 1u << 20},
                                       std::pair{"instancing_huge_scene.gltf", 12288u}}) {
        const Scene s = load(name, small);
        ASSERT_EQ(s.instanced_meshes.size(), 1u) << name;
        EXPECT_EQ(s.instanced_meshes[0].positions.size(), 12288u) << name;
        EXPECT_EQ(s.instances.size(), copies) << name;
        EXPECT_TRUE(s.positions.empty()) << name;
        EXPECT_EQ(drawn_triangles(s), std::size_t(copies) * 4096u) << name;
    }
    // Instances cost memory too: a million of them do not fit in 256 MiB.
    small.memory_budget = std::size_t(256) << 20;
    expect_load_error("instancing_million_copies.gltf",
                      "the scene needs 384 MiB (0 triangles, 1048576 instances), and only 256 MiB "
                      "of memory are available",
                      small);
}

TEST(GltfBadInput, AFlattenedSceneOverTheMemoryBudgetIsRefusedUnallocated) {
    // One mesh drawn by 1024 nodes, which glint writes out as triangles of its own.
    LoadOptions small;
    small.memory_budget = std::size_t(256) << 20;
    expect_load_error("bad/shared_mesh_huge_scene.gltf",
                      "the scene needs 960 MiB (4194304 triangles, 0 instances), and only 256 MiB "
                      "of memory are available",
                      small);
}

TEST(GltfLoader, MirroringTransformSwapsWinding) {
    const Scene s = load("mirrored.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 12u);
    ASSERT_EQ(s.triangles.size(), 4u);
    // scale (-1, 1, 1): positions mirrored in x, normal unchanged, winding swapped.
    EXPECT_TRUE(near(s.positions[1], glm::vec3(-1, 0, 0)));
    EXPECT_TRUE(near(s.normals[0], glm::vec3(0, 0, 1)));
    EXPECT_TRUE(same_cycle(s.triangles[0], {0, 2, 1})) << ::testing::PrintToString(s.triangles[0]);
    EXPECT_TRUE(near(geometric_normal(s, 0), glm::vec3(0, 0, 1)));
    // scale (1, 1, -1): positions unchanged (z = 0), normal flipped, winding swapped.
    EXPECT_TRUE(near(s.positions[4], glm::vec3(1, 0, 0)));
    EXPECT_TRUE(near(s.normals[3], glm::vec3(0, 0, -1)));
    EXPECT_TRUE(same_cycle(s.triangles[1], {3, 5, 4})) << ::testing::PrintToString(s.triangles[1]);
    EXPECT_TRUE(near(geometric_normal(s, 1), glm::vec3(0, 0, -1)));
    // scale (-1, -1, 1) is a half turn (determinant +1): winding kept.
    EXPECT_TRUE(near(s.positions[7], glm::vec3(-1, 0, 0)));
    EXPECT_TRUE(near(s.positions[8], glm::vec3(0, -1, 0)));
    EXPECT_TRUE(near(s.normals[6], glm::vec3(0, 0, 1)));
    EXPECT_EQ(s.triangles[2], glm::uvec3(6, 7, 8));
    // scale (-2, 1, 1) on the plane x + z = 1: the normal (1,0,1)/sqrt(2) becomes (-1,0,2)/sqrt(5)
    // through the inverse transpose (the plain matrix would give (-2,0,1)/sqrt(5)).
    EXPECT_TRUE(near(s.positions[9], glm::vec3(-2, 0, 0)));
    EXPECT_TRUE(near(s.positions[10], glm::vec3(-2, 1, 0)));
    EXPECT_TRUE(near(s.positions[11], glm::vec3(0, 0, 1)));
    for (int i = 9; i < 12; ++i)
        EXPECT_TRUE(near(s.normals[i], glm::vec3(-1, 0, 2) / std::sqrt(5.0f))) << i;
    EXPECT_TRUE(same_cycle(s.triangles[3], {9, 11, 10}))
        << ::testing::PrintToString(s.triangles[3]);
    // In every case the geometric normal agrees with the shading normals.
    for (std::size_t i = 0; i < s.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(glm::dot(geometric_normal(s, i), s.normals[s.triangles[i][k]]), 1.0f, eps)
                << "triangle " << i << " corner " << k;
}

// --- Cameras and lights -----------------------------------------------------------------------

/// The camera's axes are orthonormal and right-handed, and the matrix is affine.
void expect_rigid(const glm::mat4& m) {
    const glm::vec3 x(m[0]), y(m[1]), z(m[2]);
    EXPECT_NEAR(glm::length(x), 1.0f, eps);
    EXPECT_NEAR(glm::length(y), 1.0f, eps);
    EXPECT_NEAR(glm::length(z), 1.0f, eps);
    EXPECT_NEAR(glm::dot(x, y), 0.0f, eps);
    EXPECT_NEAR(glm::dot(y, z), 0.0f, eps);
    EXPECT_NEAR(glm::dot(z, x), 0.0f, eps);
    EXPECT_TRUE(near(glm::cross(x, y), z));
    EXPECT_TRUE(near(glm::vec4(m[0][3], m[1][3], m[2][3], m[3][3]), glm::vec4(0, 0, 0, 1)));
}

TEST(GltfLoader, CamerasInDepthFirstOrder) {
    const Scene s = load("cameras.gltf");
    ASSERT_EQ(s.cameras.size(), 3u);
    // Node 0 lists children [2, 1]: the orthographic camera (two levels down) comes first.
    const CameraSpec& ortho = s.cameras[0];
    EXPECT_EQ(ortho.name, "ortho_cam");
    EXPECT_EQ(ortho.projection, Projection::orthographic);
    EXPECT_FLOAT_EQ(ortho.xmag, 2.0f);
    EXPECT_FLOAT_EQ(ortho.ymag, 1.5f);
    // T(0,0,5) S(2) * T(0,0,-1) * T(0,1,0) Ry(90): at (0,2,3), looking down -X.
    EXPECT_TRUE(near(glm::vec3(ortho.to_world[3]), glm::vec3(0, 2, 3)));
    EXPECT_TRUE(near(glm::vec3(ortho.to_world[0]), glm::vec3(0, 0, -1)));
    EXPECT_TRUE(near(glm::vec3(ortho.to_world[1]), glm::vec3(0, 1, 0)));
    EXPECT_TRUE(near(glm::vec3(ortho.to_world[2]), glm::vec3(1, 0, 0)));
    expect_rigid(ortho.to_world);

    const CameraSpec& persp = s.cameras[1];
    EXPECT_EQ(persp.name, "persp_cam");  // The node's name wins over the camera's.
    EXPECT_EQ(persp.projection, Projection::perspective);
    EXPECT_FLOAT_EQ(persp.yfov, 0.7f);
    EXPECT_FLOAT_EQ(persp.aspect_ratio, 1.5f);
    // T(0,0,5) S(2) * T(1,0,0): at (2,0,5), axes unscaled.
    EXPECT_TRUE(near(glm::vec3(persp.to_world[3]), glm::vec3(2, 0, 5)));
    EXPECT_TRUE(near(glm::vec3(persp.to_world[0]), glm::vec3(1, 0, 0)));
    EXPECT_TRUE(near(glm::vec3(persp.to_world[1]), glm::vec3(0, 1, 0)));
    EXPECT_TRUE(near(glm::vec3(persp.to_world[2]), glm::vec3(0, 0, 1)));
    expect_rigid(persp.to_world);

    const CameraSpec& plain = s.cameras[2];
    EXPECT_EQ(plain.name, "noaspect");  // Unnamed node: the camera's own name.
    EXPECT_EQ(plain.projection, Projection::perspective);
    EXPECT_FLOAT_EQ(plain.yfov, 1.0f);
    EXPECT_EQ(plain.aspect_ratio, 0.0f);  // Not given in the file.
    EXPECT_TRUE(near(glm::vec3(plain.to_world[3]), glm::vec3(0, 0, 10)));
    expect_rigid(plain.to_world);
}

TEST(GltfLoader, PunctualLights) {
    const Scene s = load("lights.gltf");
    ASSERT_EQ(s.lights.size(), 3u);
    const Light& bulb = s.lights[0];
    EXPECT_EQ(bulb.name, "bulb");
    EXPECT_EQ(bulb.type, LightType::point);
    EXPECT_TRUE(near(bulb.color, glm::vec3(1, 0.5f, 0.25f)));
    EXPECT_FLOAT_EQ(bulb.intensity, 10.0f);
    EXPECT_FLOAT_EQ(bulb.range, 5.0f);
    EXPECT_TRUE(near(bulb.position, glm::vec3(1, 2, 3)));
    EXPECT_TRUE(near(bulb.direction, glm::vec3(0, 0, -1)));

    const Light& spot = s.lights[1];
    EXPECT_EQ(spot.name, "spot");
    EXPECT_EQ(spot.type, LightType::spot);
    EXPECT_TRUE(near(spot.color, glm::vec3(1, 1, 1)));  // Default colour.
    EXPECT_FLOAT_EQ(spot.intensity, 20.0f);
    EXPECT_EQ(spot.range, 0.0f);  // Infinite.
    EXPECT_FLOAT_EQ(spot.inner_cone, 0.2f);
    EXPECT_FLOAT_EQ(spot.outer_cone, 0.6f);
    // T(0,5,0) S(3) * T(1,0,0) Rx(90): at (3,5,0); -Z turns to +Y, unit despite the scale.
    EXPECT_TRUE(near(spot.position, glm::vec3(3, 5, 0)));
    EXPECT_TRUE(near(spot.direction, glm::vec3(0, 1, 0)));

    const Light& sun = s.lights[2];
    EXPECT_EQ(sun.name, "sun");
    EXPECT_EQ(sun.type, LightType::directional);
    EXPECT_TRUE(near(sun.color, glm::vec3(0.9f, 0.9f, 1)));
    EXPECT_FLOAT_EQ(sun.intensity, 3.0f);
    EXPECT_TRUE(near(sun.direction, glm::vec3(0, -1, 0)));  // Rx(-90) turns -Z to -Y.

    // No geometry: the only warning says so.
    EXPECT_TRUE(s.triangles.empty());
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_TRUE(contains(s.warnings[0], "no triangles")) << s.warnings[0];
}

// --- Scene selection --------------------------------------------------------------------------

TEST(GltfLoader, DefaultSceneAndExplicitScene) {
    const Scene by_default = load("scene_select.gltf");  // "scene": 1
    ASSERT_EQ(by_default.triangles.size(), 2u);
    EXPECT_EQ(by_default.stats.nodes, 2u);
    EXPECT_TRUE(near(by_default.positions[0], glm::vec3(10, 0, 0)));
    EXPECT_TRUE(near(by_default.positions[3], glm::vec3(20, 0, 0)));

    const Scene first = load("scene_select.gltf", scene_index(0));
    ASSERT_EQ(first.triangles.size(), 1u);
    EXPECT_EQ(first.stats.nodes, 1u);
    EXPECT_TRUE(near(first.positions[0], glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(first.positions[1], glm::vec3(1, 0, 0)));

    const Scene second = load("scene_select.gltf", scene_index(1));
    ASSERT_EQ(second.positions.size(), by_default.positions.size());
    for (std::size_t i = 0; i < second.positions.size(); ++i)
        EXPECT_TRUE(near(second.positions[i], by_default.positions[i])) << i;
}

TEST(GltfLoader, SceneIndexOutOfRangeThrows) {
    expect_load_error("scene_select.gltf", "scene 2 does not exist", scene_index(2));
}

// --- Broken files -----------------------------------------------------------------------------

TEST(GltfLoaderErrors, NodeCycle) {
    expect_load_error("bad/cycle.gltf", "cycle");
}

TEST(GltfLoaderErrors, PerspectiveCameraWithZeroFov) {
    expect_load_error("bad/camera_yfov_zero.gltf", "yfov");
}

// --- Bad-input corpus: node graph ---

TEST(GltfBadInput, NodeWithTwoParents) {
    expect_bad_input("two_parents.gltf", "node 3 has two parents, nodes 1 and 2");
}

TEST(GltfBadInput, NodeIsItsOwnChild) {
    expect_bad_input("self_child.gltf", "node 0 is its own child (the node graph has a cycle)");
}

TEST(GltfBadInput, CycleThroughTwoNodes) {
    expect_load_error("bad/cycle.gltf",
                      "node 0 is its own ancestor (the node graph has a cycle "
                      "through node 1)");
}

TEST(GltfBadInput, RootNodeThatIsAlsoAChild) {
    expect_bad_input("root_is_child.gltf",
                     "node 1 is a root node of the scene and also a child of node 0");
}

// --- Bad-input corpus: cameras ---

TEST(GltfBadInput, CameraWithNegativeYfov) {
    expect_bad_input("camera_yfov_negative.gltf", "camera 0: perspective yfov -0.5 must lie in");
}

TEST(GltfBadInput, CameraWithZeroYfov) {
    expect_load_error("bad/camera_yfov_zero.gltf",
                      "camera 0: perspective yfov 0 must lie in (0, pi)");
}

TEST(GltfBadInput, CameraWithNegativeAspectRatio) {
    expect_bad_input("camera_aspect_negative.gltf",
                     "camera 0: perspective aspectRatio -1.5 must be positive");
}

TEST(GltfBadInput, OrthographicCameraWithZeroXmagOrYmag) {
    expect_bad_input("camera_xmag_zero.gltf", "camera 0: orthographic xmag 0 must be finite");
    expect_bad_input("camera_ymag_zero.gltf", "camera 0: orthographic ymag 0 must be finite");
}

// --- Bad-input corpus: extensions ---

TEST(GltfBadInput, UnknownRequiredExtension) {
    expect_load_error("bad/required_extension.gltf",
                      "required extension KHR_techniques_webgl is not supported");
}

// --- Fuzzing regressions (tests/fuzz; run the sanitizer build to see the original failures) ---

TEST(GltfFuzzRegression, LightIndexThatIsARealNumber) {
    // "light": 1e10 went through tinygltf's GetNumberAsInt(), an undefined double-to-int cast.
    expect_load_error("bad/fuzz_light_index_real.gltf", "light 1e+10 does not exist");
}

}  // namespace
}  // namespace glint
