// shading_params on the loader fixtures: every texture slot decoded as glTF defines it, normal
// mapping through rotated and mirrored nodes, and the texture level of detail.

#include "render/material_eval.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "accel/bvh.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

Scene load(const std::string& name) {
    return load_gltf(std::filesystem::path(GLINT_SOURCE_DIR) / "tests/data/gltf" / name);
}

/// The surface point at barycentrics (b1, b2) of triangle `prim`, seen from above (+Z).
SurfacePoint hit(const Scene& s, uint32_t prim, float b1, float b2) {
    const Triangle t = s.triangle(prim);
    const glm::vec3 p = (1 - b1 - b2) * t.p0 + b1 * t.p1 + b2 * t.p2;
    return surface_at(s, Ray{p + glm::vec3(0, 0, 1), {0, 0, -1}}, Hit{1.0f, b1, b2, prim});
}

::testing::AssertionResult near(const glm::vec3& a, const glm::vec3& b, float tol) {
    if (glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec3(tol))))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                         << b.x << ", " << b.y << ", " << b.z << ")";
}

float srgb_to_linear(int byte) {
    const float c = byte / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

TEST(ShadingParams, EveryTextureSlot) {
    const Scene s = load("material_extensions.gltf");
    // Corner 0 of triangle 0 reads texel (0, 0) = (51, 102, 153, 204) / 255 through TEXCOORD_0;
    // the normal map reads texel (1, 1) = 128 / 255 through TEXCOORD_1.
    const ShadingParams p = shading_params(s, hit(s, 0, 0, 0));
    EXPECT_NEAR(p.metallic, 0.5f * 0.6f, 1e-6f);                    // metallicFactor x B.
    EXPECT_NEAR(p.roughness, 0.8f * 0.4f, 1e-6f);                   // roughnessFactor x G.
    EXPECT_NEAR(p.occlusion, 1.0f + 0.25f * (0.2f - 1.0f), 1e-6f);  // 1 + strength (R - 1).
    EXPECT_FLOAT_EQ(p.ior, 1.33f);
    EXPECT_NEAR(p.specular, 0.5f * 0.8f, 1e-6f);  // specularFactor x A.
    EXPECT_TRUE(near(p.specular_color,
                     glm::vec3(1, 0.5f, 0.25f) *
                         glm::vec3(srgb_to_linear(51), srgb_to_linear(102), srgb_to_linear(153)),
                     1e-5f));
    EXPECT_NEAR(p.transmission, 0.75f * 0.2f, 1e-6f);  // transmissionFactor x R.
    EXPECT_FALSE(p.thin_walled);
    EXPECT_TRUE(near(p.base_color, glm::vec3(1), 0));
    EXPECT_FLOAT_EQ(p.alpha, 1.0f);
    // (2 x 128/255 - 1) x (0.5, 0.5, 1): nearly flat, tilted equally along T and B.
    const float c = 2 * 128 / 255.0f - 1;
    const glm::vec3 local = glm::normalize(glm::vec3(0.5f * c, 0.5f * c, c));
    EXPECT_NEAR(glm::dot(p.normal, glm::vec3(0, 0, 1)), local.z, 1e-5f);
    EXPECT_NEAR(glm::length(p.normal), 1.0f, 1e-6f);

    const ShadingParams thin = shading_params(s, hit(s, 1, 0, 0));
    EXPECT_FLOAT_EQ(thin.transmission, 1.0f);
    EXPECT_TRUE(thin.thin_walled);
    EXPECT_FLOAT_EQ(thin.ior, 1.5f);
    EXPECT_FLOAT_EQ(thin.specular, 1.0f);
    EXPECT_TRUE(near(thin.specular_color, glm::vec3(1), 0));
    EXPECT_FLOAT_EQ(thin.occlusion, 1.0f);
    EXPECT_FLOAT_EQ(thin.metallic, 1.0f);
    EXPECT_FLOAT_EQ(thin.roughness, 1.0f);
    EXPECT_TRUE(near(thin.normal, glm::vec3(0, 0, 1), 0));  // No normal map.
}

TEST(ShadingParams, DiffuseTransmissionAndDispersion) {
    const Scene s = load("diffuse_transmission_dispersion.gltf");
    // Corner 0 of each triangle reads texel (0, 0) = (51, 102, 153, 204) / 255.
    const ShadingParams leaf = shading_params(s, hit(s, 0, 0, 0));
    EXPECT_NEAR(leaf.diffuse_transmission, 0.75f * 0.8f, 1e-6f);  // Factor x A (linear).
    EXPECT_TRUE(near(leaf.diffuse_transmission_color,
                     glm::vec3(1, 0.5f, 0.25f) *
                         glm::vec3(srgb_to_linear(51), srgb_to_linear(102), srgb_to_linear(153)),
                     1e-5f));  // Factor x RGB (sRGB).
    EXPECT_EQ(leaf.dispersion, 0.0f);

    const ShadingParams paper = shading_params(s, hit(s, 1, 0, 0));
    EXPECT_EQ(paper.diffuse_transmission, 1.0f);
    EXPECT_TRUE(near(paper.diffuse_transmission_color, glm::vec3(1), 0));

    const ShadingParams prism = shading_params(s, hit(s, 3, 0, 0));
    EXPECT_EQ(prism.dispersion, 0.5f);
    EXPECT_FALSE(prism.thin_walled);
    EXPECT_EQ(prism.diffuse_transmission, 0.0f);
    EXPECT_EQ(shading_params(s, hit(s, 4, 0, 0)).dispersion, 0.0f);            // Negative: 0 used.
    EXPECT_EQ(shading_params(s, hit(s, 7, 0, 0)).diffuse_transmission, 0.0f);  // Beside unlit.
}

/// The fixture's tilted texel in tangent space: (2 tex - 1) x (0.8, 0.8, 1).
glm::vec3 tilted_texel() {
    return (2.0f * glm::vec3(204, 166, 230) / 255.0f - 1.0f) * glm::vec3(0.8f, 0.8f, 1.0f);
}

TEST(ShadingParams, NormalMapUnderRotatedAndMirroredNodes) {
    const Scene s = load("normal_map.gltf");
    const glm::vec3 c = tilted_texel();
    // Generated tangents: T = +X, B = +Y in the mesh; given TANGENT: T = +Y, B = -X.
    const glm::vec3 generated = glm::normalize(c);
    const glm::vec3 given = glm::normalize(glm::vec3(-c.y, c.x, c.z));
    struct Case {
        const char* node;
        uint32_t triangle;
        glm::vec3 expected;  // The mesh-space mapped normal carried through the node.
    };
    for (const Case& k : {
             Case{"plain", 0, generated},
             Case{"rotated", 2, {-generated.y, generated.x, generated.z}},
             Case{"mirrored", 4, {-generated.x, generated.y, generated.z}},
             Case{"given", 6, given},
             Case{"given_mirrored", 8, {given.x, -given.y, given.z}},
             // Stretched 2x along X: T, B and N keep their directions.
             Case{"flat_stretched", 10, generated},
             // The map's UVs turned a quarter: T = -Y, B = +X.
             Case{"rotated_map", 16, glm::normalize(glm::vec3(c.y, -c.x, c.z))},
         }) {
        for (const glm::vec2 b : {glm::vec2(0.25f, 0.25f), glm::vec2(0.6f, 0.1f)}) {
            const SurfacePoint sp = hit(s, k.triangle, b.x, b.y);
            ASSERT_TRUE(sp.front_face) << k.node;
            EXPECT_TRUE(near(shading_params(s, sp).normal, k.expected, 2e-6f)) << k.node;
        }
    }
}

TEST(ShadingParams, MappedNormalStaysAboveTheSurface) {
    // The texel (255, 128, 0) at scale 2 points below the surface, towards +X: the normal is
    // bent back to just above the tangent plane, still leaning towards +X.
    const Scene s = load("normal_map.gltf");
    const glm::vec3 n = shading_params(s, hit(s, 12, 0.25f, 0.25f)).normal;
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    EXPECT_GT(n.z, 0.0f);
    EXPECT_LT(n.z, 0.02f);
    EXPECT_GT(n.x, 0.99f);
}

TEST(ShadingParams, TextureLevelFromTheFootprint) {
    // The 8x8 checkerboard on the unit quad: 8 texels per world unit. At (b1, b2) =
    // (0.25, 0.4375) triangle 0 reads the centre of texel (5, 4), which is white.
    const Scene s = load("checker.gltf");
    const SurfacePoint mip = hit(s, 0, 0.25f, 0.4375f);
    const SurfacePoint level0 = hit(s, 2, 0.25f, 0.4375f);
    ASSERT_NEAR(mip.texcoords[0].x, 5.5f / 8, 1e-6f);
    ASSERT_NEAR(mip.texcoords[0].y, 4.5f / 8, 1e-6f);
    EXPECT_NEAR(mip.uv_density.x, 1.0f, 1e-6f);
    auto grey = [&](const SurfacePoint& sp, float footprint) {
        return shading_params(s, sp, footprint).base_color.g;
    };
    EXPECT_FLOAT_EQ(grey(mip, 0.0f), 1.0f);       // The texel itself.
    EXPECT_FLOAT_EQ(grey(mip, 1.0f / 8), 1.0f);   // One texel wide: still level 0.
    EXPECT_NEAR(grey(mip, 0.25f), 0.5f, 1e-6f);   // Level 1: every 2x2 block averages to 0.5.
    EXPECT_NEAR(grey(mip, 100.0f), 0.5f, 1e-6f);  // Far past the 1x1 level: its average.
    // Between level 0 and 1: a blend of the (bilinear) texel and the average.
    const float between = grey(mip, std::sqrt(2.0f) / 8);
    EXPECT_GT(between, 0.5f);
    EXPECT_LT(between, 1.0f);
    // minFilter LINEAR has no mipmaps: level 0 at any footprint.
    EXPECT_FLOAT_EQ(grey(level0, 100.0f), 1.0f);
    EXPECT_FLOAT_EQ(base_color(s, mip, 100.0f).g, grey(mip, 100.0f));
}

/// Correlation of the mapped normals' tilt with the offset from each bump's centre, per cell of
/// a glTF sample made of bumps: rays straight down -Z on a grid, hits grouped into connected
/// cells; a cell's x (y) value is sum(n.x dx) / sqrt(sum n.x^2 sum dx^2). Every bump's normal
/// leans away from its centre, so both are positive in every cell, real or normal-mapped; a
/// flipped green channel or handedness makes the normal-mapped cells' y (or x) negative. (The
/// values stay near 1/3, not 1: a bump's flat surround dilutes them.)
std::vector<glm::vec2> bump_correlations(const Scene& s) {
    const std::vector<Triangle> tris = geometry_triangles(s);
    const Bvh bvh(tris);
    constexpr int n = 200;
    const glm::vec3 lo = s.bounds.lo, hi = s.bounds.hi;
    std::vector<int> cell(n * n, -1);
    std::vector<glm::vec3> normal(n * n), position(n * n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const glm::vec3 o{lo.x + (hi.x - lo.x) * (x + 0.5f) / n,
                              lo.y + (hi.y - lo.y) * (y + 0.5f) / n, hi.z + 1};
            const Ray ray{o, {0, 0, -1}};
            const std::optional<Hit> h = bvh.intersect(ray);
            if (!h) continue;
            const SurfacePoint sp = surface_at(s, ray, *h);
            if (!sp.front_face) continue;
            cell[y * n + x] = 0;
            normal[y * n + x] = shading_params(s, sp).normal;
            position[y * n + x] = sp.position;
        }
    // Connected components (4-neighbours) of the hit pixels.
    int cells = 0;
    for (int start = 0; start < n * n; ++start) {
        if (cell[start] != 0) continue;
        ++cells;
        std::vector<int> stack{start};
        cell[start] = cells;
        while (!stack.empty()) {
            const int i = stack.back();
            stack.pop_back();
            const int x = i % n, y = i / n;
            for (const glm::ivec2 d :
                 {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)}) {
                const int nx = x + d.x, ny = y + d.y;
                if (nx < 0 || ny < 0 || nx >= n || ny >= n || cell[ny * n + nx] != 0) continue;
                cell[ny * n + nx] = cells;
                stack.push_back(ny * n + nx);
            }
        }
    }
    std::vector<glm::vec2> out;
    for (int c = 1; c <= cells; ++c) {
        glm::vec3 centre(0.0f);
        int count = 0;
        for (int i = 0; i < n * n; ++i)
            if (cell[i] == c) centre += position[i], ++count;
        if (count < 300) continue;  // Labels and glyphs, not bumps.
        centre /= float(count);
        glm::dvec2 sum_nd(0.0), sum_nn(0.0), sum_dd(0.0);
        for (int i = 0; i < n * n; ++i) {
            if (cell[i] != c) continue;
            const glm::dvec2 d = glm::dvec2(position[i] - centre), t = glm::dvec2(normal[i]);
            sum_nd += t * d;
            sum_nn += t * t;
            sum_dd += d * d;
        }
        // Flat parts (the base plate, labels) have no tilt to correlate.
        if (sum_nn.x + sum_nn.y < 0.01 * count) continue;
        out.push_back(glm::vec2(sum_nd / glm::sqrt(sum_nn * sum_dd)));
    }
    return out;
}

TEST(ShadingParams, NormalTangentSamplesLeanEveryBumpOutwards) {
    for (const char* name : {"NormalTangentTest", "NormalTangentMirrorTest"}) {
        const std::filesystem::path file = std::filesystem::path("/work/shared/gltf-samples") /
                                           name / "glTF" / (std::string(name) + ".gltf");
        if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not available";
        const Scene s = load_gltf(file);
        const std::vector<glm::vec2> cells = bump_correlations(s);
        EXPECT_GE(cells.size(), 30u) << name;  // 15 real and 15 mapped bumps at least.
        for (const glm::vec2 c : cells) {
            EXPECT_GT(c.x, 0.2f) << name;
            EXPECT_GT(c.y, 0.2f) << name;
        }
    }
}

}  // namespace
}  // namespace glint
