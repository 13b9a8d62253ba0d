// Reading .gltf and .glb files (src/scene/gltf_file.cpp): buffers in data URIs and in files
// beside the .gltf, the GLB container, and the JSON. Fixtures in tests/data/gltf/ (regenerate them
// with tests/data/make_fixtures.py).

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

// --- Buffers ----------------------------------------------------------------------------------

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

// --- Broken files -----------------------------------------------------------------------------

TEST(GltfLoaderErrors, MissingFile) {
    expect_load_error("does_not_exist.gltf", "no such file");
}

TEST(GltfLoaderErrors, InvalidJson) {
    expect_load_error("bad/invalid_json.gltf", "parse error");
}

// --- Bad-input corpus: the GLB container, JSON and buffer files ---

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

TEST(GltfBadInput, MissingBinFile) {
    expect_bad_input("missing_bin.gltf", "File not found : missing_bin.bin");
}

}  // namespace
}  // namespace glint
