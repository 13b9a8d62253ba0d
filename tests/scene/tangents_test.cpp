// generate_tangents: glTF's handedness convention, degenerate input, and agreement with the
// MikkTSpace tangents an exporter wrote into a sample model.

#include "scene/tangents.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>

#include "scene/gltf_loader.h"

namespace glint {
namespace {

const std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const std::vector<glm::uvec3> quad_triangles = {{0, 1, 2}, {0, 2, 3}};

TEST(Tangents, UprightImageGivesPositiveHandedness) {
    // u along +X, v running down the image along -Y: glTF's bitangent cross(n, t) * w must
    // point up the image (+Y), so w = +1.
    const std::vector<glm::vec2> uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    const auto t = generate_tangents(quad, {}, uv, quad_triangles);
    ASSERT_EQ(t.size(), 4u);
    for (const glm::vec4& v : t) {
        EXPECT_NEAR(v.x, 1.0f, 1e-6f);
        EXPECT_NEAR(v.y, 0.0f, 1e-6f);
        EXPECT_NEAR(v.z, 0.0f, 1e-6f);
        EXPECT_EQ(v.w, 1.0f);
    }
}

TEST(Tangents, MirroredUvsFlipTheHandedness) {
    // The image flipped vertically on the quad (v running up): the bitangent must point down.
    const std::vector<glm::vec2> v_up = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec4& t : generate_tangents(quad, {}, v_up, quad_triangles)) {
        EXPECT_NEAR(t.x, 1.0f, 1e-6f);
        EXPECT_EQ(t.w, -1.0f);
    }
    // Flipped horizontally (u running along -X): the tangent turns round, w = -1 again.
    const std::vector<glm::vec2> u_left = {{1, 1}, {0, 1}, {0, 0}, {1, 0}};
    for (const glm::vec4& t : generate_tangents(quad, {}, u_left, quad_triangles)) {
        EXPECT_NEAR(t.x, -1.0f, 1e-6f);
        EXPECT_EQ(t.w, -1.0f);
    }
}

TEST(Tangents, OrthogonalToTheVertexNormal) {
    // Tilted vertex normals: the tangent is Gram-Schmidt-projected off each one.
    const std::vector<glm::vec3> normals = {glm::normalize(glm::vec3(1, 0, 1)),
                                            {0, 0, 1},
                                            {0, 0, 1},
                                            glm::normalize(glm::vec3(0, 1, 2))};
    const std::vector<glm::vec2> uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    const auto t = generate_tangents(quad, normals, uv, quad_triangles);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_NEAR(glm::dot(glm::vec3(t[i]), normals[i]), 0.0f, 1e-6f) << i;
        EXPECT_NEAR(glm::length(glm::vec3(t[i])), 1.0f, 1e-6f) << i;
        EXPECT_GT(t[i].x, 0.7f) << i;
    }
}

TEST(Tangents, DegenerateUvsGiveNoTangent) {
    const std::vector<glm::vec2> same(4, glm::vec2(0.5f));
    for (const glm::vec4& t : generate_tangents(quad, {}, same, quad_triangles))
        EXPECT_EQ(t, glm::vec4(0, 0, 0, 1));
    // UVs along a line: the UV map has no inverse either.
    const std::vector<glm::vec2> line = {{0, 0}, {1, 1}, {2, 2}, {3, 3}};
    for (const glm::vec4& t : generate_tangents(quad, {}, line, quad_triangles))
        EXPECT_EQ(t, glm::vec4(0, 0, 0, 1));
}

TEST(Tangents, AgreeWithTheExportersMikkTSpaceTangents) {
    // NormalTangentMirrorTest (glTF sample models) carries TANGENT from Blender's MikkTSpace,
    // with mirrored UV islands; regenerating them from the same mesh must agree in handedness
    // everywhere and in direction nearly everywhere (today: all 2770 vertices within 1 degree).
    const std::filesystem::path file =
        "/work/shared/gltf-samples/NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not available";
    const Scene s = load_gltf(file);
    const auto generated = generate_tangents(s.positions, s.normals, s.texcoords0, s.triangles);
    ASSERT_EQ(generated.size(), s.tangents.size());
    std::size_t same_sign = 0, within_10_degrees = 0, within_1_degree = 0;
    for (std::size_t i = 0; i < generated.size(); ++i) {
        same_sign += generated[i].w == s.tangents[i].w;
        const float cosine = glm::dot(glm::vec3(generated[i]), glm::vec3(s.tangents[i]));
        within_10_degrees += cosine > 0.985f;
        within_1_degree += cosine > 0.99985f;
    }
    const double n = double(generated.size());
    std::printf(
        "generated vs exported tangents: same handedness %zu of %zu, within 10 degrees "
        "%zu, within 1 degree %zu\n",
        same_sign, generated.size(), within_10_degrees, within_1_degree);
    EXPECT_EQ(same_sign, generated.size());
    EXPECT_GT(within_1_degree / n, 0.99) << within_1_degree << " of " << n;
    EXPECT_GT(within_10_degrees / n, 0.999) << within_10_degrees << " of " << n;
}

}  // namespace
}  // namespace glint
