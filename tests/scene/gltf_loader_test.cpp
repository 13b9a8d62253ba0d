// Loader tests on the hand-written fixtures of tests/data/gltf/ (regenerate them with
// tests/data/make_fixtures.py). Each fixture exercises one feature with values known exactly.

#include "scene/gltf_loader.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "accel/bvh.h"
#include "base/error.h"
#include "render/camera.h"
#include "render/direct_integrator.h"
#include "render/renderer.h"

namespace glm {
// Lets GoogleTest print triangles in failure messages.
inline void PrintTo(const uvec3& v, std::ostream* os) {
    *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
}  // namespace glm

namespace glint {
namespace {

namespace fs = std::filesystem;

constexpr float eps = 1e-6f;

fs::path fixture(const std::string& name) {
    return fs::path(GLINT_SOURCE_DIR) / "tests" / "data" / "gltf" / name;
}

Scene load(const std::string& name, const LoadOptions& options = {}) {
    return load_gltf(fixture(name), options);
}

/// Component-wise |a - b| <= tol for glm vectors, with both printed on failure.
template <int N>
::testing::AssertionResult near(const glm::vec<N, float>& actual,
                                const glm::vec<N, float>& expected, float tol = eps) {
    bool ok = true;
    for (int i = 0; i < N; ++i) ok = ok && std::abs(actual[i] - expected[i]) <= tol;
    if (ok) return ::testing::AssertionSuccess();
    auto str = [](const glm::vec<N, float>& v) {
        std::string s = "(";
        for (int i = 0; i < N; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
        return s + ")";
    };
    return ::testing::AssertionFailure() << "actual " << str(actual) << " vs expected "
                                         << str(expected) << " (tol " << tol << ")";
}

/// The same triangle with the same winding: equal up to a cyclic rotation of its corners.
bool same_cycle(const glm::uvec3& a, const glm::uvec3& b) {
    return a == b || a == glm::uvec3(b.y, b.z, b.x) || a == glm::uvec3(b.z, b.x, b.y);
}

/// The unit geometric normal cross(p1 - p0, p2 - p0) of triangle i.
glm::vec3 geometric_normal(const Scene& s, std::size_t i) {
    const Triangle t = s.triangle(i);
    return glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
}

bool contains(const std::string& haystack, const std::string& needle) {
    return haystack.find(needle) != std::string::npos;
}

/// Loading `name` must throw glint::Error naming the file and saying `phrase`.
void expect_load_error(const std::string& name, const std::string& phrase,
                       const LoadOptions& options = {}) {
    SCOPED_TRACE(name);
    try {
        load(name, options);
        ADD_FAILURE() << "no exception";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_TRUE(contains(msg, name)) << msg;
        EXPECT_TRUE(contains(msg, phrase)) << "expected '" << phrase << "' in: " << msg;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than glint::Error: " << e.what();
    }
}

/// Every array that is per vertex or per triangle has the right length.
void expect_consistent(const Scene& s) {
    const std::size_t n = s.positions.size();
    EXPECT_EQ(s.normals.size(), n);
    EXPECT_EQ(s.texcoords0.size(), n);
    EXPECT_EQ(s.texcoords1.size(), n);
    EXPECT_EQ(s.colors.size(), n);
    EXPECT_EQ(s.triangle_materials.size(), s.triangles.size());
    ASSERT_FALSE(s.materials.empty());
    for (const glm::uvec3& t : s.triangles) {
        EXPECT_LT(t.x, n);
        EXPECT_LT(t.y, n);
        EXPECT_LT(t.z, n);
    }
    for (uint32_t m : s.triangle_materials) EXPECT_LT(m, s.materials.size());
}

// --- Buffers, indices, topologies -------------------------------------------------------------

TEST(GltfLoader, TriangleFromDataUri) {
    const Scene s = load("triangle_datauri.gltf");
    expect_consistent(s);
    EXPECT_EQ(s.source, fixture("triangle_datauri.gltf").string());
    ASSERT_EQ(s.positions.size(), 3u);
    EXPECT_TRUE(near(s.positions[0], glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(s.positions[1], glm::vec3(1, 0, 0)));
    EXPECT_TRUE(near(s.positions[2], glm::vec3(0, 1, 0)));
    ASSERT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(near(s.normals[i], glm::vec3(0, 0, 1)));
        EXPECT_TRUE(near(s.texcoords0[i], glm::vec2(0)));
        EXPECT_TRUE(near(s.colors[i], glm::vec4(1)));  // No COLOR_0: white.
    }
    // Only the appended default material, used by the material-less primitive.
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "(default)");
    EXPECT_EQ(s.triangle_materials, std::vector<uint32_t>{0});
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(1, 1, 0)));
    EXPECT_EQ(s.stats.nodes, 1u);
    EXPECT_EQ(s.stats.meshes, 1u);
    EXPECT_EQ(s.stats.primitives, 1u);
    EXPECT_EQ(s.stats.instances, 1u);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_TRUE(s.cameras.empty());
    EXPECT_TRUE(s.lights.empty());
    EXPECT_TRUE(s.textures.empty());
    EXPECT_TRUE(s.images.empty());
}

TEST(GltfLoader, ExternalBufferFile) {
    const Scene s = load("external_buffer.gltf");
    expect_consistent(s);
    const std::vector<glm::vec3> expected = {
        {-1, -1, 0.5f}, {1, -1, 0.5f}, {1, 1, 0.5f}, {-1, 1, 0.5f}};
    ASSERT_EQ(s.positions.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_TRUE(near(s.positions[i], expected[i])) << i;
        EXPECT_TRUE(near(s.normals[i], glm::vec3(0, 0, 1))) << i;
    }
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(s.triangles[1], glm::uvec3(0, 2, 3));
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(-1, -1, 0.5f)));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(1, 1, 0.5f)));
    EXPECT_TRUE(s.warnings.empty());
}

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

void expect_permuted_quad(const std::string& name) {
    SCOPED_TRACE(name);
    const Scene s = load(name);
    expect_consistent(s);
    const std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    ASSERT_EQ(s.positions.size(), quad.size());
    for (std::size_t i = 0; i < quad.size(); ++i) EXPECT_TRUE(near(s.positions[i], quad[i])) << i;
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(3, 0, 1));
    EXPECT_EQ(s.triangles[1], glm::uvec3(1, 2, 3));
    EXPECT_TRUE(s.warnings.empty());
}

TEST(GltfLoader, UnsignedByteIndices) {
    expect_permuted_quad("u8_indices.gltf");
}

TEST(GltfLoader, UnsignedIntIndices) {
    expect_permuted_quad("u32_indices.gltf");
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

// --- Accessor decoding ------------------------------------------------------------------------

TEST(GltfLoader, InterleavedAttributesWithStrideAndOffset) {
    const Scene s = load("interleaved_stride.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 3u);
    EXPECT_TRUE(near(s.positions[0], glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(s.positions[1], glm::vec3(2, 0, 0)));
    EXPECT_TRUE(near(s.positions[2], glm::vec3(0, 2, 0)));
    EXPECT_TRUE(near(s.normals[0], glm::vec3(0.6f, 0, 0.8f)));
    EXPECT_TRUE(near(s.normals[1], glm::vec3(0, 0.6f, 0.8f)));
    EXPECT_TRUE(near(s.normals[2], glm::vec3(0, 0, 1)));
    EXPECT_TRUE(near(s.texcoords0[0], glm::vec2(0.25f, 0.5f)));
    EXPECT_TRUE(near(s.texcoords0[1], glm::vec2(0.75f, 0.5f)));
    EXPECT_TRUE(near(s.texcoords0[2], glm::vec2(0.25f, 1.0f)));
    ASSERT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(2, 2, 0)));  // The junk 99s are not vertices.
}

TEST(GltfLoader, NormalizedTexcoordsAndColours) {
    const Scene s = load("normalized_attrs.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 6u);
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(s.triangles[1], glm::uvec3(3, 4, 5));
    EXPECT_TRUE(near(s.positions[3], glm::vec3(2, 0, 0)));
    // Primitive 0: u8 TEXCOORD_0 (x / 255) with a 4-byte stride, u8 VEC4 COLOR_0.
    EXPECT_TRUE(near(s.texcoords0[0], glm::vec2(0, 1)));
    EXPECT_TRUE(near(s.texcoords0[1], glm::vec2(1, 0)));
    EXPECT_TRUE(near(s.texcoords0[2], glm::vec2(51 / 255.0f, 102 / 255.0f)));
    EXPECT_TRUE(near(s.colors[0], glm::vec4(1, 0, 0, 1)));
    EXPECT_TRUE(near(s.colors[1], glm::vec4(0, 1, 0, 128 / 255.0f)));
    EXPECT_TRUE(near(s.colors[2], glm::vec4(0, 0, 1, 0)));
    // Primitive 1: u16 TEXCOORD_0 (x / 65535), float VEC3 COLOR_0 with alpha 1.
    EXPECT_TRUE(near(s.texcoords0[3], glm::vec2(0, 1)));
    EXPECT_TRUE(near(s.texcoords0[4], glm::vec2(1, 0)));
    EXPECT_TRUE(near(s.texcoords0[5], glm::vec2(13107 / 65535.0f, 32768 / 65535.0f)));
    EXPECT_TRUE(near(s.colors[3], glm::vec4(0.1f, 0.2f, 0.3f, 1)));
    EXPECT_TRUE(near(s.colors[4], glm::vec4(0.4f, 0.5f, 0.6f, 1)));
    EXPECT_TRUE(near(s.colors[5], glm::vec4(0.7f, 0.8f, 0.9f, 1)));
    EXPECT_EQ(s.stats.primitives, 2u);
}

TEST(GltfLoader, SparseAccessors) {
    const Scene s = load("sparse.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.positions.size(), 7u);
    // Primitive 0: base quad, vertices 1 and 3 substituted.
    EXPECT_TRUE(near(s.positions[0], glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(s.positions[1], glm::vec3(2, 0, 0)));
    EXPECT_TRUE(near(s.positions[2], glm::vec3(1, 1, 0)));
    EXPECT_TRUE(near(s.positions[3], glm::vec3(0, 3, 0)));
    // Primitive 1: no bufferView, so zeros with vertices 1 and 2 substituted.
    EXPECT_TRUE(near(s.positions[4], glm::vec3(0, 0, 0), 0.0f));  // Exactly zero.
    EXPECT_TRUE(near(s.positions[5], glm::vec3(4, 0, 0)));
    EXPECT_TRUE(near(s.positions[6], glm::vec3(0, 4, 0)));
    ASSERT_EQ(s.triangles.size(), 3u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(s.triangles[1], glm::uvec3(0, 2, 3));
    EXPECT_EQ(s.triangles[2], glm::uvec3(4, 5, 6));
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(4, 4, 0)));
}

TEST(GltfLoader, BinaryGlb) {
    const Scene s = load("mesh.glb");
    expect_consistent(s);
    const std::vector<glm::vec3> expected = {{0, 0, -1}, {2, 0, -1}, {2, 1, -1}, {0, 1, -1}};
    ASSERT_EQ(s.positions.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_TRUE(near(s.positions[i], expected[i])) << i;
        EXPECT_TRUE(near(s.normals[i], glm::vec3(0, 0, 1))) << i;
    }
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(s.triangles[1], glm::uvec3(0, 2, 3));
    EXPECT_EQ(s.stats.instances, 1u);
    EXPECT_TRUE(s.warnings.empty());
}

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

// --- Materials and textures -------------------------------------------------------------------

/// The sRGB transfer function's inverse (IEC 61966-2-1), in double for a reference value.
float srgb_to_linear(int byte) {
    const double c = byte / 255.0;
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

TEST(GltfLoader, Materials) {
    const Scene s = load("materials.gltf");
    expect_consistent(s);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.materials.size(), 3u);
    EXPECT_EQ(s.triangle_materials, (std::vector<uint32_t>{0, 1, 2}));

    const Material& masked = s.materials[0];
    EXPECT_EQ(masked.name, "masked");
    EXPECT_TRUE(near(masked.base_color_factor, glm::vec4(1, 0.5f, 0.25f, 0.75f)));
    EXPECT_FLOAT_EQ(masked.metallic_factor, 0.25f);
    EXPECT_FLOAT_EQ(masked.roughness_factor, 0.625f);
    EXPECT_EQ(masked.alpha_mode, AlphaMode::mask);
    EXPECT_FLOAT_EQ(masked.alpha_cutoff, 0.3f);
    EXPECT_TRUE(masked.double_sided);
    EXPECT_EQ(masked.base_color_texture.texture, 0);
    EXPECT_EQ(masked.base_color_texture.texcoord, 1);
    EXPECT_EQ(masked.emissive_texture.texture, -1);
    EXPECT_TRUE(near(masked.emissive_factor, glm::vec3(0)));
    EXPECT_FLOAT_EQ(masked.emissive_strength, 1.0f);

    const Material& glow = s.materials[1];
    EXPECT_EQ(glow.name, "glow");
    EXPECT_TRUE(near(glow.emissive_factor, glm::vec3(1, 0.5f, 0)));
    EXPECT_FLOAT_EQ(glow.emissive_strength, 4.0f);
    EXPECT_EQ(glow.alpha_mode, AlphaMode::blend);
    EXPECT_FLOAT_EQ(glow.alpha_cutoff, 0.5f);
    EXPECT_FALSE(glow.double_sided);
    EXPECT_EQ(glow.base_color_texture.texture, -1);
    EXPECT_EQ(glow.emissive_texture.texture, 0);  // Same glTF texture, same colour space: shared.
    EXPECT_EQ(glow.emissive_texture.texcoord, 0);
    EXPECT_TRUE(near(glow.base_color_factor, glm::vec4(1)));
    EXPECT_FLOAT_EQ(glow.metallic_factor, 1.0f);
    EXPECT_FLOAT_EQ(glow.roughness_factor, 1.0f);

    const Material& fallback = s.materials[2];
    EXPECT_EQ(fallback.name, "(default)");
    EXPECT_TRUE(near(fallback.base_color_factor, glm::vec4(1)));
    EXPECT_EQ(fallback.alpha_mode, AlphaMode::opaque);
    EXPECT_EQ(fallback.base_color_texture.texture, -1);

    ASSERT_EQ(s.textures.size(), 1u);
    const Texture& tex = s.textures[0];
    EXPECT_EQ(tex.image, 0u);
    EXPECT_EQ(tex.sampler.wrap_s, Wrap::clamp_to_edge);
    EXPECT_EQ(tex.sampler.wrap_t, Wrap::mirrored_repeat);
    EXPECT_EQ(tex.sampler.mag_filter, Filter::nearest);
    EXPECT_EQ(tex.sampler.min_filter, Filter::linear);

    // The 2x2 PNG, decoded from sRGB to linear; alpha stays linear.
    ASSERT_EQ(s.images.size(), 1u);
    const RgbaImage& img = s.images[0];
    ASSERT_EQ(img.width, 2);
    ASSERT_EQ(img.height, 2);
    ASSERT_EQ(img.pixels.size(), 4u);
    const float s128 = srgb_to_linear(128);
    EXPECT_NEAR(s128, 0.2158605f, 1e-6f);
    constexpr float tol = 1e-5f;  // OpenImageIO converts with a fast pow, good to ~1e-6.
    EXPECT_TRUE(near(img.at(0, 0), glm::vec4(s128, 0, 1, 1), tol));
    EXPECT_TRUE(near(img.at(1, 0), glm::vec4(1, s128, 0, 1), tol));
    EXPECT_TRUE(near(img.at(0, 1), glm::vec4(0, 0, 0, 128 / 255.0f), tol));
    EXPECT_TRUE(near(img.at(1, 1),
                     glm::vec4(srgb_to_linear(64), srgb_to_linear(191), srgb_to_linear(32), 1),
                     tol));

    // TEXCOORD_1 of the first primitive, which the base colour texture reads.
    EXPECT_TRUE(near(s.texcoords1[0], glm::vec2(0.5f, 0.5f)));
    EXPECT_TRUE(near(s.texcoords1[1], glm::vec2(0.75f, 0.5f)));
    EXPECT_TRUE(near(s.texcoords1[2], glm::vec2(0.5f, 0.75f)));
    EXPECT_TRUE(near(s.texcoords0[1], glm::vec2(1, 0)));
    EXPECT_TRUE(near(s.texcoords0[2], glm::vec2(0, 1)));
}

TEST(GltfLoader, MaterialExtensionsAndCoreTextures) {
    const Scene s = load("material_extensions.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.materials.size(), 5u);
    // extensionsUsed: the supported ones once each, in file order; the unknown one warns.
    EXPECT_EQ(s.stats.extensions,
              (std::vector<std::string>{"KHR_materials_ior", "KHR_materials_specular",
                                        "KHR_materials_transmission", "KHR_materials_volume"}));

    const Material& e = s.materials[0];
    EXPECT_EQ(e.name, "everything");
    EXPECT_FLOAT_EQ(e.metallic_factor, 0.5f);
    EXPECT_FLOAT_EQ(e.roughness_factor, 0.8f);
    // Every data slot shares the linear decoding of glTF texture 0; the specular colour is sRGB.
    for (const TextureRef* t : {&e.metallic_roughness_texture, &e.normal_texture,
                                &e.occlusion_texture, &e.specular_texture, &e.transmission_texture})
        EXPECT_EQ(t->texture, 0);
    EXPECT_EQ(e.specular_color_texture.texture, 1);
    EXPECT_EQ(e.normal_texture.texcoord, 1);
    EXPECT_FLOAT_EQ(e.normal_scale, 0.5f);
    EXPECT_FLOAT_EQ(e.occlusion_strength, 0.25f);
    EXPECT_FLOAT_EQ(e.ior, 1.33f);
    EXPECT_FLOAT_EQ(e.specular_factor, 0.5f);
    EXPECT_TRUE(near(e.specular_color_factor, glm::vec3(1, 0.5f, 0.25f)));
    EXPECT_FLOAT_EQ(e.transmission_factor, 0.75f);
    EXPECT_FLOAT_EQ(e.thickness_factor, 0.2f);
    EXPECT_FALSE(e.thin_walled());
    EXPECT_FLOAT_EQ(e.attenuation_distance, 3.0f);
    EXPECT_TRUE(near(e.attenuation_color, glm::vec3(0.9f, 0.8f, 0.7f)));
    EXPECT_EQ(e.extensions,
              (std::vector<std::string>{"KHR_materials_ior", "KHR_materials_specular",
                                        "KHR_materials_transmission", "KHR_materials_volume"}));

    const Material& thin = s.materials[1];
    EXPECT_FLOAT_EQ(thin.transmission_factor, 1.0f);
    EXPECT_EQ(thin.transmission_texture.texture, -1);
    EXPECT_TRUE(thin.thin_walled());  // No KHR_materials_volume: a thin wall.
    EXPECT_FLOAT_EQ(thin.ior, 1.5f);
    EXPECT_FLOAT_EQ(thin.specular_factor, 1.0f);
    EXPECT_EQ(thin.metallic_roughness_texture.texture, -1);
    EXPECT_EQ(thin.normal_texture.texture, -1);
    EXPECT_FLOAT_EQ(thin.normal_scale, 1.0f);
    EXPECT_FLOAT_EQ(thin.occlusion_strength, 1.0f);

    // Out-of-range values fall back to the defaults, each with one warning.
    const Material& bad = s.materials[2];
    EXPECT_FLOAT_EQ(bad.ior, 1.5f);
    EXPECT_FLOAT_EQ(bad.specular_factor, 1.0f);
    EXPECT_TRUE(bad.thin_walled());
    const std::string file = fixture("material_extensions.gltf").string();
    EXPECT_EQ(s.warnings,
              (std::vector<std::string>{
                  file + ": extension EXT_glint_unknown is not supported; ignored",
                  file + ": material 2 'bad_values': KHR_materials_ior ior 0.5 is not >= 1; 1.5 "
                         "used",
                  file + ": material 2 'bad_values': specularFactor must be a number >= 0; 1 "
                         "used"}));

    // The samplers' minFilters: unset = trilinear, then NEAREST, LINEAR (no mipmaps) and the
    // three mipmap modes.
    const Material& m = s.materials[3];
    struct Expected {
        const TextureRef& ref;
        Filter min;
        MipFilter mip;
    };
    for (const Expected& x :
         {Expected{e.normal_texture, Filter::linear, MipFilter::linear},
          Expected{m.base_color_texture, Filter::nearest, MipFilter::none},
          Expected{m.emissive_texture, Filter::linear, MipFilter::none},
          Expected{m.normal_texture, Filter::nearest, MipFilter::nearest},
          Expected{m.occlusion_texture, Filter::linear, MipFilter::nearest},
          Expected{m.transmission_texture, Filter::linear, MipFilter::linear}}) {
        const TextureSampler& sampler = s.textures.at(x.ref.texture).sampler;
        EXPECT_EQ(sampler.min_filter, x.min) << "texture " << x.ref.texture;
        EXPECT_EQ(sampler.mip_filter, x.mip) << "texture " << x.ref.texture;
    }
    EXPECT_EQ(s.textures.at(e.normal_texture.texture).sampler.mag_filter, Filter::nearest);

    // Two decodings of the one 2x2 image (linear and sRGB), each with its 1x1 mipmap level.
    ASSERT_EQ(s.images.size(), 2u);
    ASSERT_EQ(s.mip_levels.size(), 2u);
    EXPECT_TRUE(near(s.images[0].at(0, 0), glm::vec4(0.2f, 0.4f, 0.6f, 0.8f), 1e-6f));
    EXPECT_TRUE(near(s.images[1].at(0, 0),
                     glm::vec4(srgb_to_linear(51), srgb_to_linear(102), srgb_to_linear(153), 0.8f),
                     1e-5f));
    for (const auto& levels : s.mip_levels) {
        ASSERT_EQ(levels.size(), 1u);
        EXPECT_EQ(levels[0].width, 1);
        EXPECT_EQ(levels[0].height, 1);
    }
    // Texels (0,0) .. (1,1) of the linear image are 0.2/0.4/0.6/0.8, 1, 0 and 128/255.
    const float mean_r = (0.2f + 1.0f + 0.0f + 128 / 255.0f) / 4;
    EXPECT_NEAR(s.mip_levels[0][0].pixels[0].r, mean_r, 1e-5f);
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

// --- Scene selection --------------------------------------------------------------------------

TEST(GltfLoader, DefaultSceneAndExplicitScene) {
    const Scene by_default = load("scene_select.gltf");  // "scene": 1
    ASSERT_EQ(by_default.triangles.size(), 2u);
    EXPECT_EQ(by_default.stats.nodes, 2u);
    EXPECT_TRUE(near(by_default.positions[0], glm::vec3(10, 0, 0)));
    EXPECT_TRUE(near(by_default.positions[3], glm::vec3(20, 0, 0)));

    const Scene first = load("scene_select.gltf", LoadOptions{0});
    ASSERT_EQ(first.triangles.size(), 1u);
    EXPECT_EQ(first.stats.nodes, 1u);
    EXPECT_TRUE(near(first.positions[0], glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(first.positions[1], glm::vec3(1, 0, 0)));

    const Scene second = load("scene_select.gltf", LoadOptions{1});
    ASSERT_EQ(second.positions.size(), by_default.positions.size());
    for (std::size_t i = 0; i < second.positions.size(); ++i)
        EXPECT_TRUE(near(second.positions[i], by_default.positions[i])) << i;
}

TEST(GltfLoader, SceneIndexOutOfRangeThrows) {
    expect_load_error("scene_select.gltf", "scene 2 does not exist", LoadOptions{2});
}

// --- Broken files -----------------------------------------------------------------------------

TEST(GltfLoaderErrors, MissingFile) {
    expect_load_error("does_not_exist.gltf", "no such file");
}

TEST(GltfLoaderErrors, InvalidJson) {
    expect_load_error("bad_json.gltf", "parse error");
}

TEST(GltfLoaderErrors, IndexPastVertexCount) {
    expect_load_error("bad_index.gltf", "index 3 exceeds vertex count 3");
}

TEST(GltfLoaderErrors, AccessorPastEndOfBufferView) {
    expect_load_error("bad_accessor_range.gltf", "bytes 0 to 48 of bufferView 0, which has 36");
}

TEST(GltfLoaderErrors, StrideSmallerThanElement) {
    expect_load_error("bad_stride.gltf", "byteStride 8 is smaller than its element size 12");
}

TEST(GltfLoaderErrors, NodeCycle) {
    expect_load_error("bad_cycle.gltf", "cycle");
}

TEST(GltfLoaderErrors, UnsupportedRequiredExtension) {
    expect_load_error("bad_extension.gltf",
                      "required extension EXT_meshopt_compression is not supported");
}

TEST(GltfLoaderErrors, PerspectiveCameraWithZeroFov) {
    expect_load_error("bad_camera.gltf", "yfov");
}

// === Bad-input corpus (tests/data/gltf/bad/, written by make_fixtures.py's bad_inputs()) =======
// Fatal cases throw one glint::Error whose message is a single line "<file>: <where>: <what>";
// recoverable cases ("warn_*" and the degenerate triangles) load with one warning and keep
// every good triangle, and render without dropped samples.

/// The message of the glint::Error that loading bad/`name` throws ("" and a failure if none).
std::string bad_input_error(const std::string& name) {
    try {
        load("bad/" + name);
        ADD_FAILURE() << name << ": loaded without an error";
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << name << ": threw something other than glint::Error: " << e.what();
    }
    return "";
}

/// Loading bad/`name` fails with the one-line "<path>: ..." message containing `phrase`.
void expect_bad_input(const std::string& name, const std::string& phrase) {
    SCOPED_TRACE(name);
    const std::string msg = bad_input_error(name);
    EXPECT_EQ(msg.rfind(fixture("bad/" + name).string() + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(contains(msg, phrase)) << "expected '" << phrase << "' in: " << msg;
}

/// The scene has exactly one warning, naming the file and containing `phrase`.
void expect_one_warning(const Scene& s, const std::string& name, const std::string& phrase) {
    ASSERT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
    EXPECT_EQ(s.warnings[0].rfind(fixture("bad/" + name).string() + ": ", 0), 0u) << s.warnings[0];
    EXPECT_TRUE(contains(s.warnings[0], phrase))
        << "expected '" << phrase << "' in: " << s.warnings[0];
}

/// Renders the scene small through its framing camera: no sample may be NaN or infinite.
void expect_clean_render(const Scene& s) {
    const Bvh bvh(scene_triangles(s));
    const Tracer tracer(s, bvh);
    const DirectIntegrator integrator(tracer, default_environment(s));
    RenderOptions opt;
    opt.width = opt.height = 24;
    opt.spp = 2;
    RenderStats stats;
    const Film film =
        render(Camera(framing_camera(s.bounds, 1.0f), 24, 24), integrator, opt, &stats);
    EXPECT_EQ(stats.dropped_samples, 0u);
    float coverage = 0.0f;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const FilmPixel& p = film.at(x, y);
            ASSERT_TRUE(std::isfinite(p.rgb.r + p.rgb.g + p.rgb.b)) << x << ", " << y;
            coverage += p.alpha;
        }
    EXPECT_GT(coverage, 0.0f);  // The good geometry is in view.
}

/// The quad the recoverable cases share: two triangles over (0,0,0)-(1,1,0).
void expect_quad(const Scene& s, std::size_t triangles = 2) {
    expect_consistent(s);
    EXPECT_EQ(s.triangles.size(), triangles);
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(0, 0, 0)));
}

// --- GLB container and JSON ---

TEST(GltfBadInput, TruncatedGlb) {
    expect_bad_input("truncated.glb", "GLB header: length 824 bytes, but the file has only 549");
}

TEST(GltfBadInput, GlbWithBadMagic) {
    expect_bad_input("bad_magic.glb", "GLB header: magic 'glTX', expected 'glTF'");
}

TEST(GltfBadInput, GlbChunkPastEndOfFile) {
    // 8 bytes too long: the case tinygltf itself would accept and read past the end.
    expect_bad_input("chunk_past_end.glb",
                     "GLB chunk 1 (BIN): 116 bytes from byte 716 run past the end of the file "
                     "(824 bytes)");
}

TEST(GltfBadInput, GlbJsonChunkLengthWrong) {
    expect_bad_input("json_chunk_length.glb",
                     "GLB chunk 1: type 0x00000000 at byte 716, expected BIN (0x004E4942); is the "
                     "JSON chunk's length (696) right?");
}

TEST(GltfBadInput, GlbWithInvalidJson) {
    expect_bad_input("invalid_json.glb", "parse error at line 1, column 33");
}

TEST(GltfBadInput, GlbVersion1) {
    expect_bad_input("version_1.glb", "GLB header: version 1 is not supported (expected 2)");
}

TEST(GltfBadInput, GlbWithTrailingBytesWarns) {
    const Scene s = load("bad/warn_trailing_bytes.glb");
    expect_quad(s);
    expect_one_warning(s, "warn_trailing_bytes.glb",
                       "GLB header: length 824 bytes; the 8 bytes after it are ignored");
}

// --- Buffers and accessors ---

TEST(GltfBadInput, BufferViewPastBuffer) {
    expect_bad_input("view_past_buffer.gltf",
                     "accessor 0: bufferView 0 (bytes 64 + 48) runs past the end of buffer 0 (108 "
                     "bytes)");
}

TEST(GltfBadInput, AccessorOffsetPastBufferView) {
    expect_bad_input("accessor_offset_past_view.gltf",
                     "accessor 0: needs bytes 1099511627776 to 1099511627824 of bufferView 0, "
                     "which has 48");
}

TEST(GltfBadInput, AccessorOffsetThatWrapsAround) {
    // byteOffset 2^64 - 16: offset + size wraps to 32, which a plain sum would let through.
    expect_bad_input("accessor_offset_wraps.gltf",
                     "accessor 0: needs bytes 18446744073709551600 to 18446744073709551600 + 48 "
                     "of bufferView 0");
}

TEST(GltfBadInput, NegativeCount) {
    // tinygltf's own message; it does not say which accessor.
    expect_bad_input("count_negative.gltf", "'count' property is not a positive integer");
}

TEST(GltfBadInput, AbsurdCount) {
    expect_bad_input("count_huge.gltf", "accessor 0: count 1099511627776 is absurd");
}

/// Peak resident memory of this process so far, in bytes.
long long peak_rss_bytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return (long long)usage.ru_maxrss * 1024;
}

TEST(GltfBadInput, LargeCountIsRefusedBeforeAllocating) {
    // 2^28 - 1 u32 indices (1 GiB) claimed from a 12-byte bufferView: refused, not allocated.
    const long long before = peak_rss_bytes();
    expect_bad_input("index_count_huge.gltf",
                     "accessor 2: needs bytes 0 to 1073741820 of bufferView 2, which has 12");
    EXPECT_LT(peak_rss_bytes() - before, 256ll << 20);
}

TEST(GltfBadInput, IndexPastVertexCount) {
    expect_bad_input("index_past_vertex_count.gltf",
                     "accessor 2: index 3 exceeds vertex count 3 (mesh 0 primitive 0)");
}

TEST(GltfBadInput, StrideSmallerThanElement) {
    expect_bad_input("normal_stride_too_small.gltf",
                     "accessor 1: byteStride 4 is smaller than its element size 12");
}

TEST(GltfBadInput, MissingBinFile) {
    expect_bad_input("missing_bin.gltf", "File not found : missing_bin.bin");
}

// --- Node graph ---

TEST(GltfBadInput, NodeWithTwoParents) {
    expect_bad_input("two_parents.gltf", "node 3 has two parents, nodes 1 and 2");
}

TEST(GltfBadInput, NodeIsItsOwnChild) {
    expect_bad_input("self_child.gltf", "node 0 is its own child (the node graph has a cycle)");
}

TEST(GltfBadInput, CycleThroughTwoNodes) {
    expect_load_error("bad_cycle.gltf",
                      "node 0 is its own ancestor (the node graph has a cycle "
                      "through node 1)");
}

TEST(GltfBadInput, RootNodeThatIsAlsoAChild) {
    expect_bad_input("root_is_child.gltf",
                     "node 1 is a root node of the scene and also a child of node 0");
}

// --- Cameras ---

TEST(GltfBadInput, CameraWithNegativeYfov) {
    expect_bad_input("camera_yfov_negative.gltf", "camera 0: perspective yfov -0.5 must lie in");
}

TEST(GltfBadInput, CameraWithZeroYfov) {
    expect_load_error("bad_camera.gltf", "camera 0: perspective yfov 0 must lie in (0, pi)");
}

TEST(GltfBadInput, CameraWithNegativeAspectRatio) {
    expect_bad_input("camera_aspect_negative.gltf",
                     "camera 0: perspective aspectRatio -1.5 must be positive");
}

TEST(GltfBadInput, OrthographicCameraWithZeroXmagOrYmag) {
    expect_bad_input("camera_xmag_zero.gltf", "camera 0: orthographic xmag 0 must be finite");
    expect_bad_input("camera_ymag_zero.gltf", "camera 0: orthographic ymag 0 must be finite");
}

TEST(GltfBadInput, CameraWithZeroAspectRatioUsesTheOutputRatio) {
    // tinygltf cannot tell "aspectRatio": 0 from a missing one; both mean "the output's".
    const Scene s = load("bad/camera_aspect_zero.gltf");
    expect_quad(s);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_EQ(s.cameras[0].aspect_ratio, 0.0f);
    EXPECT_EQ(default_resolution(&s.cameras[0]), glm::ivec2(1280, 720));
}

TEST(GltfBadInput, OrthographicCameraWithNegativeMagnificationWarns) {
    for (const char* axis : {"xmag", "ymag"}) {
        const std::string name = std::string("warn_camera_") + axis + "_negative.gltf";
        SCOPED_TRACE(name);
        const Scene s = load("bad/" + name);
        expect_quad(s);
        expect_one_warning(s, name,
                           std::string("camera 0: orthographic ") + axis + " " +
                               (axis[0] == 'x' ? "-2" : "-1") + " is negative, which mirrors");
        ASSERT_EQ(s.cameras.size(), 1u);
        EXPECT_EQ(default_resolution(&s.cameras[0]), glm::ivec2(1440, 720));  // |xmag / ymag|.
    }
}

// --- Unreadable images: the texture is dropped, the geometry kept ---

void expect_untextured_quad(const std::string& name, const std::string& phrase) {
    SCOPED_TRACE(name);
    const Scene s = load("bad/" + name);
    expect_quad(s);
    expect_one_warning(s, name, phrase);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].base_color_texture.texture, -1);
    EXPECT_TRUE(s.images.empty());
    EXPECT_TRUE(s.textures.empty());
}

TEST(GltfBadInput, MissingImageFileWarns) {
    expect_untextured_quad("warn_missing_image.gltf",
                           "image 0 'missing.png': file not found; texture ignored");
}

TEST(GltfBadInput, GarbageImageWarns) {
    expect_untextured_quad("warn_garbage_image.gltf",
                           "image 0 'garbage.png': unrecognised image format; texture ignored");
}

TEST(GltfBadInput, CorruptPngWarns) {
    expect_untextured_quad("warn_corrupt_image.gltf",
                           "image 0 'corrupt.png': cannot decode image: PNG read error");
}

TEST(GltfBadInput, HugeImageIsNotAllocated) {
    // The header declares 10^6 x 10^6 pixels (16 TB as float RGBA); only the header is read.
    const long long before = peak_rss_bytes();
    expect_untextured_quad("warn_huge_image.gltf",
                           "image 0 'huge.png': image size 1000000x1000000 is too large");
    EXPECT_LT(peak_rss_bytes() - before, 256ll << 20);
}

// --- Geometry that cannot be rendered as is ---

TEST(GltfBadInput, TextureIndexBeyondIntInAMaterialExtension) {
    expect_load_error("bad/extension_texture_index_huge.gltf",
                      "material 0: texture 2147483647 does not exist");
}

TEST(GltfBadInput, NonFinitePositionsSkipThoseTrianglesOnce) {
    const Scene s = load("bad/warn_nan_positions.gltf");
    expect_consistent(s);
    expect_one_warning(s, "warn_nan_positions.gltf",
                       "mesh 0 primitive 1: 3 triangles with NaN or infinite positions skipped");
    // The quad plus the one finite triangle of primitive 1, (2,0,0) (3,0,0) (3,1,0).
    ASSERT_EQ(s.triangles.size(), 3u);
    for (std::size_t i = 0; i < s.triangles.size(); ++i) {
        const Triangle t = s.triangle(i);
        for (const glm::vec3& p : {t.p0, t.p1, t.p2})
            EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << i;
    }
    // The unused NaN and infinite vertices do not reach the bounds (which frame the camera).
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(0, 0, 0)));
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(3, 1, 0)));
    expect_clean_render(s);
}

TEST(GltfBadInput, DegenerateTrianglesLoadAndRender) {
    const Scene s = load("bad/degenerate_triangles.gltf");
    expect_consistent(s);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.triangles.size(), 6u);  // Kept: the intersector rejects what cannot be hit.
    for (const glm::vec3& n : s.normals) {
        const float len = glm::length(n);
        EXPECT_TRUE(len == 0.0f || std::abs(len - 1.0f) < eps) << len;  // Zero when undefined.
    }
    expect_clean_render(s);
}

TEST(GltfBadInput, UnknownRequiredExtension) {
    expect_load_error("bad_extension.gltf",
                      "required extension EXT_meshopt_compression is not supported");
}

// --- Fuzzing regressions (tests/fuzz; run the sanitizer build to see the original failures) ---

TEST(GltfFuzzRegression, BvhOverCentroidsCloserThanBinResolution) {
    // A fan of five vertices around 3e-38: the BVH's bin scale 16 / extent overflowed to +inf
    // and the lowest centroid's bin became int(NaN), undefined behaviour.
    const Scene s = load("fuzz_bvh_tiny_centroids.gltf");
    expect_consistent(s);
    ASSERT_EQ(s.triangles.size(), 3u);
    const Bvh bvh(scene_triangles(s));
    const Ray ray{{2e-38f, 1e-38f, 1}, {0, 0, -1}};
    EXPECT_EQ(bvh.occluded(ray), bvh.intersect(ray).has_value());
}

TEST(GltfFuzzRegression, LightIndexThatIsARealNumber) {
    // "light": 1e10 went through tinygltf's GetNumberAsInt(), an undefined double-to-int cast.
    expect_load_error("fuzz_light_index_real.gltf", "light 1e+10 does not exist");
}

TEST(GltfFuzzRegression, HugeAccessorWithoutBufferView) {
    // 2^28 - 1 zero VEC3s from 200 bytes of JSON: 3 GiB before anything could fail.
    expect_load_error("fuzz_zero_accessor_huge_count.gltf",
                      "accessor 0: count 268435455 without a bufferView is absurd");
}

}  // namespace
}  // namespace glint
