// Accessor decoding (src/scene/gltf_accessors.cpp): index types, byteStride and byteOffset,
// normalised integers, sparse substitution, and the bounds checks on all of them. Fixtures in
// tests/data/gltf/ (regenerate them with tests/data/make_fixtures.py).

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

// --- Index types ------------------------------------------------------------------------------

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

// --- Broken files -----------------------------------------------------------------------------

TEST(GltfLoaderErrors, AccessorPastEndOfBufferView) {
    expect_load_error("bad/accessor_range.gltf", "bytes 0 to 48 of bufferView 0, which has 36");
}

TEST(GltfLoaderErrors, StrideSmallerThanElement) {
    expect_load_error("bad/position_stride_too_small.gltf",
                      "byteStride 8 is smaller than its element size 12");
}

// --- Bad-input corpus: buffers and accessors ---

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

TEST(GltfBadInput, LargeCountIsRefusedBeforeAllocating) {
    // 2^28 - 1 u32 indices (1 GiB) claimed from a 12-byte bufferView: refused, not allocated.
    const long long before = peak_rss_bytes();
    expect_bad_input("index_count_huge.gltf",
                     "accessor 2: needs bytes 0 to 1073741820 of bufferView 2, which has 12");
    EXPECT_LT(peak_rss_bytes() - before, 256ll << 20);
}

TEST(GltfBadInput, StrideSmallerThanElement) {
    expect_bad_input("normal_stride_too_small.gltf",
                     "accessor 1: byteStride 4 is smaller than its element size 12");
}

// --- Fuzzing regressions (tests/fuzz; run the sanitizer build to see the original failures) ---

TEST(GltfFuzzRegression, HugeAccessorWithoutBufferView) {
    // 2^28 - 1 zero VEC3s from 200 bytes of JSON: 3 GiB before anything could fail.
    expect_load_error("bad/fuzz_zero_accessor_huge_count.gltf",
                      "accessor 0: count 268435455 without a bufferView is absurd");
}

}  // namespace
}  // namespace glint
