// sample_texture: filters, wrap modes and the texel-centre convention (uv (0, 0) is the top-left
// corner of the first row; texel centres sit at half-integers of uv * size).

#include "scene/texture.h"
#include "image/mipmap.h"
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace glint {
namespace {

constexpr float eps = 1e-6f;

/// An image whose texel (x, y) holds red = x, green = y, blue = 10 y + x, alpha 1.
RgbaImage ramp(int w, int h) {
    RgbaImage img;
    img.width = w;
    img.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.pixels.push_back({float(x), float(y), 10.0f * y + x, 1});
    return img;
}

TextureSampler sampler(Filter filter, Wrap s = Wrap::repeat, Wrap t = Wrap::repeat) {
    TextureSampler out;
    out.wrap_s = s;
    out.wrap_t = t;
    out.mag_filter = filter;
    out.min_filter = filter;
    return out;
}

::testing::AssertionResult near(const glm::vec4& a, const glm::vec4& b, float tol = eps) {
    for (int i = 0; i < 4; ++i)
        if (!(std::abs(a[i] - b[i]) <= tol))
            return ::testing::AssertionFailure()
                   << "(" << a.x << ", " << a.y << ", " << a.z << ", " << a.w << ") vs (" << b.x
                   << ", " << b.y << ", " << b.z << ", " << b.w << ")";
    return ::testing::AssertionSuccess();
}

/// The red channel of a nearest lookup in a 4 x 1 ramp: which column was chosen.
float column(Wrap wrap, float u) {
    const RgbaImage img = ramp(4, 1);
    return sample_texture(img, sampler(Filter::nearest, wrap), {u, 0.5f}).x;
}

/// The red channel of a bilinear lookup in a 4 x 1 ramp.
float lerped(Wrap wrap, float u) {
    const RgbaImage img = ramp(4, 1);
    return sample_texture(img, sampler(Filter::linear, wrap), {u, 0.5f}).x;
}

TEST(Texture, NearestPicksTheTexelUnderUv) {
    const RgbaImage img = ramp(2, 2);
    const TextureSampler s = sampler(Filter::nearest);
    // Texel centres: (0.25, 0.25) is the first row's first texel; v grows downwards.
    EXPECT_TRUE(near(sample_texture(img, s, {0.25f, 0.25f}), img.at(0, 0)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.75f, 0.25f}), img.at(1, 0)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.25f, 0.75f}), img.at(0, 1)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.75f, 0.75f}), img.at(1, 1)));
    // Just inside the top-left corner, and just either side of the texel border at u = 0.5.
    EXPECT_TRUE(near(sample_texture(img, s, {0.01f, 0.01f}), img.at(0, 0)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.49f, 0.01f}), img.at(0, 0)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.51f, 0.01f}), img.at(1, 0)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.01f, 0.99f}), img.at(0, 1)));
}

TEST(Texture, LinearInterpolatesBetweenTexelCentres) {
    const RgbaImage img = ramp(2, 2);
    const TextureSampler s = sampler(Filter::linear, Wrap::clamp_to_edge, Wrap::clamp_to_edge);
    // At a texel centre: exactly that texel.
    EXPECT_TRUE(near(sample_texture(img, s, {0.25f, 0.25f}), img.at(0, 0)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.75f, 0.75f}), img.at(1, 1)));
    // Midway between the two top texels, and the centre of all four.
    EXPECT_TRUE(near(sample_texture(img, s, {0.5f, 0.25f}), glm::vec4(0.5f, 0, 0.5f, 1)));
    EXPECT_TRUE(near(sample_texture(img, s, {0.5f, 0.5f}), glm::vec4(0.5f, 0.5f, 5.5f, 1)));
    // A quarter of the way from texel 0 to texel 1 in both directions.
    EXPECT_TRUE(near(sample_texture(img, s, {0.375f, 0.375f}), glm::vec4(0.25f, 0.25f, 2.75f, 1)));
    // The corner (0, 0) clamps to the first texel.
    EXPECT_TRUE(near(sample_texture(img, s, {0.0f, 0.0f}), img.at(0, 0)));
}

TEST(Texture, LinearWithRepeatBlendsAcrossTheBorder) {
    const RgbaImage img = ramp(2, 2);
    const TextureSampler s = sampler(Filter::linear);
    // uv (0, 0) lies between the four corner texels of the tiled image: their mean.
    EXPECT_TRUE(near(sample_texture(img, s, {0.0f, 0.0f}), glm::vec4(0.5f, 0.5f, 5.5f, 1)));
    // The 4 x 1 ramp: uv 0 averages texel 3 and texel 0, uv 1 too.
    EXPECT_NEAR(lerped(Wrap::repeat, 0.0f), 1.5f, eps);
    EXPECT_NEAR(lerped(Wrap::repeat, 1.0f), 1.5f, eps);
    EXPECT_NEAR(lerped(Wrap::repeat, 0.3125f), 0.75f, eps);  // 3/4 of the way from 0 to 1.
    EXPECT_NEAR(lerped(Wrap::repeat, 1.3125f), 0.75f, eps);  // The same, one tile on.
}

TEST(Texture, LinearAtEdgesWithClampAndMirror) {
    EXPECT_NEAR(lerped(Wrap::clamp_to_edge, 0.0f), 0.0f, eps);
    EXPECT_NEAR(lerped(Wrap::clamp_to_edge, 1.0f), 3.0f, eps);
    EXPECT_NEAR(lerped(Wrap::clamp_to_edge, -5.0f), 0.0f, eps);
    EXPECT_NEAR(lerped(Wrap::mirrored_repeat, 0.0f), 0.0f, eps);  // Texel 0 and its mirror.
    EXPECT_NEAR(lerped(Wrap::mirrored_repeat, 1.0f), 3.0f, eps);
    // 1.0625: x = 3.75 lies between texel 3 and its mirror image (texel 3 again).
    EXPECT_NEAR(lerped(Wrap::mirrored_repeat, 1.0625f), 3.0f, eps);
    // 1.1875: x = 4.25 is between mirrored columns 3 and 2, a quarter of the way.
    EXPECT_NEAR(lerped(Wrap::mirrored_repeat, 1.1875f), 2.75f, eps);
}

TEST(Texture, NearestRepeat) {
    EXPECT_EQ(column(Wrap::repeat, 0.125f), 0.0f);
    EXPECT_EQ(column(Wrap::repeat, 0.875f), 3.0f);
    EXPECT_EQ(column(Wrap::repeat, 1.125f), 0.0f);
    EXPECT_EQ(column(Wrap::repeat, 1.375f), 1.0f);
    EXPECT_EQ(column(Wrap::repeat, -0.125f), 3.0f);
    EXPECT_EQ(column(Wrap::repeat, -0.875f), 0.0f);
    EXPECT_EQ(column(Wrap::repeat, -3.625f), 1.0f);  // -3.625 + 4 = 0.375.
}

TEST(Texture, NearestClampToEdge) {
    EXPECT_EQ(column(Wrap::clamp_to_edge, 0.375f), 1.0f);
    EXPECT_EQ(column(Wrap::clamp_to_edge, 1.125f), 3.0f);
    EXPECT_EQ(column(Wrap::clamp_to_edge, 7.0f), 3.0f);
    EXPECT_EQ(column(Wrap::clamp_to_edge, -0.125f), 0.0f);
    EXPECT_EQ(column(Wrap::clamp_to_edge, -3.0f), 0.0f);
}

TEST(Texture, NearestMirroredRepeat) {
    // Columns over u: [0,1) -> 0 1 2 3, [1,2) -> 3 2 1 0, [2,3) -> 0 1 2 3, [-1,0) -> 3 2 1 0.
    EXPECT_EQ(column(Wrap::mirrored_repeat, 0.125f), 0.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, 0.875f), 3.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, 1.125f), 3.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, 1.375f), 2.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, 1.875f), 0.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, 2.125f), 0.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, 2.625f), 2.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, -0.125f), 0.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, -0.375f), 1.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, -0.875f), 3.0f);
    EXPECT_EQ(column(Wrap::mirrored_repeat, -1.125f), 3.0f);
}

TEST(Texture, WrapModesApplyPerAxis) {
    const RgbaImage img = ramp(2, 2);
    // s clamps, t mirrors: u = 1.25 stays in column 1, v = 1.25 mirrors back to row 1.
    const TextureSampler s = sampler(Filter::nearest, Wrap::clamp_to_edge, Wrap::mirrored_repeat);
    EXPECT_TRUE(near(sample_texture(img, s, {1.25f, 1.25f}), img.at(1, 1)));
    EXPECT_TRUE(near(sample_texture(img, s, {1.25f, 1.75f}), img.at(1, 0)));
    EXPECT_TRUE(near(sample_texture(img, s, {-1.75f, 1.75f}), img.at(0, 0)));
    // The other way round: s repeats, t clamps.
    const TextureSampler r = sampler(Filter::nearest, Wrap::repeat, Wrap::clamp_to_edge);
    EXPECT_TRUE(near(sample_texture(img, r, {1.25f, 1.25f}), img.at(0, 1)));
    EXPECT_TRUE(near(sample_texture(img, r, {1.75f, -3.0f}), img.at(1, 0)));
}

TEST(Texture, MagnificationFilterIsUsedThroughout) {
    const RgbaImage img = ramp(2, 2);
    TextureSampler s = sampler(Filter::linear, Wrap::clamp_to_edge, Wrap::clamp_to_edge);
    s.min_filter = Filter::nearest;
    EXPECT_TRUE(near(sample_texture(img, s, {0.5f, 0.25f}), glm::vec4(0.5f, 0, 0.5f, 1)));
    s.mag_filter = Filter::nearest;
    s.min_filter = Filter::linear;
    EXPECT_TRUE(near(sample_texture(img, s, {0.51f, 0.25f}), img.at(1, 0)));
}

TEST(Texture, DegenerateInputs) {
    // An empty image reads as white.
    EXPECT_TRUE(
        near(sample_texture(RgbaImage{}, sampler(Filter::linear), {0.5f, 0.5f}), glm::vec4(1)));
    // A 1 x 1 image is constant everywhere, for either filter.
    RgbaImage one;
    one.width = one.height = 1;
    one.pixels = {{0.25f, 0.5f, 0.75f, 1}};
    for (Filter f : {Filter::nearest, Filter::linear})
        for (glm::vec2 uv : {glm::vec2(0.5f), glm::vec2(-7.3f, 12.9f), glm::vec2(1, 0)})
            EXPECT_TRUE(near(sample_texture(one, sampler(f), uv), one.pixels[0]));
    // NaN and huge coordinates must not crash or read out of bounds; the result is a texel mix.
    const RgbaImage img = ramp(2, 2);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (Filter f : {Filter::nearest, Filter::linear})
        for (Wrap w : {Wrap::repeat, Wrap::clamp_to_edge, Wrap::mirrored_repeat})
            for (glm::vec2 uv :
                 {glm::vec2(nan, 0.5f), glm::vec2(0.5f, nan), glm::vec2(1e30f, -1e30f),
                  glm::vec2(std::numeric_limits<float>::infinity())}) {
                const glm::vec4 c = sample_texture(img, sampler(f, w, w), uv);
                for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isfinite(c[i]));
                EXPECT_GE(c.x, 0.0f);
                EXPECT_LE(c.x, 1.0f);
            }
}

TEST(TextureTransform, IdentityByDefault) {
    const TextureRef ref;
    EXPECT_EQ(ref.transform({0.3f, 0.7f}), glm::vec2(0.3f, 0.7f));
}

TEST(TextureTransform, TranslationTimesRotationTimesScale) {
    // KHR_texture_transform: uv' = T(offset) R(rotation) S(scale) uv, with
    // R = [cos sin; -sin cos]. A quarter turn maps (1, 0) to (0, -1).
    TextureRef ref;
    const float c = std::cos(1.5707963f), s = std::sin(1.5707963f);
    const glm::vec2 scale{2.0f, 3.0f}, offset{0.5f, 0.25f};
    ref.uv_row0 = {c * scale.x, s * scale.y, offset.x};
    ref.uv_row1 = {-s * scale.x, c * scale.y, offset.y};
    const glm::vec2 a = ref.transform({1.0f, 0.0f});
    EXPECT_NEAR(a.x, 0.5f, 1e-6f);
    EXPECT_NEAR(a.y, 0.25f - 2.0f, 1e-6f);
    const glm::vec2 b = ref.transform({0.0f, 1.0f});
    EXPECT_NEAR(b.x, 0.5f + 3.0f, 1e-6f);
    EXPECT_NEAR(b.y, 0.25f, 1e-6f);
}

// --- Mipmaps and the level of detail ----------------------------------------------------------

/// A w x h checkerboard of one-texel black and white squares, (0, 0) black.
RgbaImage checkerboard(int w, int h) {
    RgbaImage img;
    img.width = w;
    img.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.pixels.push_back(glm::vec4(float((x + y) % 2)));
    return img;
}

TEST(Mipmap, HalvesDownToOneTexelAndAveragesAreas) {
    const RgbaImage img = checkerboard(8, 8);
    const std::vector<RgbaImage> levels = mip_levels(img);
    ASSERT_EQ(levels.size(), 3u);  // 4x4, 2x2, 1x1.
    for (std::size_t i = 0; i < levels.size(); ++i) {
        EXPECT_EQ(levels[i].width, 8 >> (i + 1));
        EXPECT_EQ(levels[i].height, 8 >> (i + 1));
        for (const glm::vec4& p : levels[i].pixels) EXPECT_TRUE(near(p, glm::vec4(0.5f), 1e-6f));
    }
    // A ramp's 2x2 averages: level 1 texel (0, 0) is the mean of texels (0..1, 0..1).
    const std::vector<RgbaImage> ramps = mip_levels(ramp(4, 4));
    ASSERT_EQ(ramps.size(), 2u);
    EXPECT_EQ(ramps[0].width, 2);
    EXPECT_EQ(ramps[0].height, 2);
    EXPECT_TRUE(near(ramps[0].at(0, 0), glm::vec4(0.5f, 0.5f, 5.5f, 1), 1e-5f));
    EXPECT_TRUE(near(ramps[0].at(1, 0), glm::vec4(2.5f, 0.5f, 7.5f, 1), 1e-5f));
    EXPECT_TRUE(near(ramps[0].at(0, 1), glm::vec4(0.5f, 2.5f, 25.5f, 1), 1e-5f));
    EXPECT_TRUE(near(ramps[1].at(0, 0), glm::vec4(1.5f, 1.5f, 16.5f, 1), 1e-5f));
    // Nothing below a single texel or an empty image.
    EXPECT_TRUE(mip_levels(checkerboard(1, 1)).empty());
    EXPECT_TRUE(mip_levels(RgbaImage{}).empty());
}

TEST(Mipmap, PyramidCostsAtMostAThirdMoreThanLevel0) {
    // Square, odd, elongated and thin sizes: halving until the short side is one texel.
    struct Case {
        glm::ivec2 size, last;
    };
    for (const Case& c : {Case{{64, 64}, {1, 1}}, Case{{37, 21}, {2, 1}}, Case{{64, 2}, {32, 1}},
                          Case{{300, 1}, {300, 1}}, Case{{1, 5}, {1, 5}}, Case{{2, 3}, {1, 1}}}) {
        const RgbaImage img = checkerboard(c.size.x, c.size.y);
        std::size_t texels = 0;
        glm::ivec2 size = c.size;
        for (const RgbaImage& level : mip_levels(img)) {
            size /= 2;
            EXPECT_EQ(level.width, size.x);
            EXPECT_EQ(level.height, size.y);
            EXPECT_EQ(level.pixels.size(), std::size_t(size.x) * size.y);
            texels += level.pixels.size();
        }
        EXPECT_EQ(size, c.last) << c.size.x << "x" << c.size.y;
        EXPECT_LE(3 * texels, img.pixels.size()) << c.size.x << "x" << c.size.y;
    }
}

TEST(Mipmap, TrilinearLookupFollowsTheLevelOfDetail) {
    const RgbaImage img = checkerboard(8, 8);
    const std::vector<RgbaImage> levels = mip_levels(img);
    TextureSampler s = sampler(Filter::nearest);
    s.min_filter = Filter::linear;
    s.mip_filter = MipFilter::linear;
    const glm::vec2 uv{1.5f / 8, 0.5f / 8};  // Texel (1, 0): white.
    // lod <= 0 magnifies: level 0 through the (nearest) magFilter, exactly the texel.
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, 0.0f), glm::vec4(1)));
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, -3.0f), glm::vec4(1)));
    EXPECT_TRUE(near(sample_texture(img, levels, s, {0.5f / 8, 0.5f / 8}, 0.0f), glm::vec4(0)));
    // Half-way to level 1 (all 0.5): the bilinear level-0 value (white at its centre) blended
    // half with 0.5.
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, 0.5f), glm::vec4(0.75f)));
    // Level 1 and beyond, and far past the coarsest level: the average.
    for (float lod : {1.0f, 2.5f, 3.0f, 40.0f, std::numeric_limits<float>::infinity()})
        EXPECT_TRUE(near(sample_texture(img, levels, s, uv, lod), glm::vec4(0.5f))) << lod;
    // NaN falls back to level 0.
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, std::nanf("")), glm::vec4(1)));
}

TEST(Mipmap, MinFilterWithoutMipmapsReadsLevel0) {
    const RgbaImage img = checkerboard(8, 8);
    const std::vector<RgbaImage> levels = mip_levels(img);
    TextureSampler s = sampler(Filter::linear);
    s.min_filter = Filter::nearest;
    s.mip_filter = MipFilter::none;  // glTF minFilter NEAREST.
    const glm::vec2 uv{1.4f / 8, 0.5f / 8};
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, 5.0f), glm::vec4(1)));
    // Magnified, the magFilter (linear) blends towards the black neighbour instead.
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, 0.0f), glm::vec4(0.9f), 1e-5f));
    // *_MIPMAP_NEAREST: the nearest level, no blending between levels.
    s.mip_filter = MipFilter::nearest;
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, 0.4f), glm::vec4(1)));
    EXPECT_TRUE(near(sample_texture(img, levels, s, uv, 0.6f), glm::vec4(0.5f)));
}

TEST(Mipmap, RayConeLevelOfDetail) {
    const RgbaImage img = checkerboard(8, 8);
    // A footprint of one texel (1/8 world unit at 1 UV unit per world unit) is level 0; each
    // doubling of the footprint, of the UV density or of the transform's scale adds a level.
    EXPECT_NEAR(texture_lod(0.125f, 1.0f, 1.0f, img), 0.0f, 1e-6f);
    EXPECT_NEAR(texture_lod(0.25f, 1.0f, 1.0f, img), 1.0f, 1e-6f);
    EXPECT_NEAR(texture_lod(0.125f, 2.0f, 1.0f, img), 1.0f, 1e-6f);
    EXPECT_NEAR(texture_lod(0.125f, 1.0f, 4.0f, img), 2.0f, 1e-6f);
    // A non-square texture counts its geometric mean size: 32 x 2 texels is 8 per UV unit.
    EXPECT_NEAR(texture_lod(0.125f, 1.0f, 1.0f, checkerboard(32, 2)), 0.0f, 1e-6f);
    EXPECT_EQ(texture_lod(0.0f, 1.0f, 1.0f, img), -std::numeric_limits<float>::infinity());
    EXPECT_EQ(texture_lod(1.0f, 0.0f, 1.0f, img), -std::numeric_limits<float>::infinity());
}

TEST(Mipmap, UvDensityIsTheRootOfTheAreaRatio) {
    const Triangle t{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};                // World area 2.
    EXPECT_NEAR(uv_density(t, {0, 0}, {1, 0}, {0, 1}), 0.5f, 1e-6f);  // UV area 1/2.
    EXPECT_NEAR(uv_density(t, {0, 0}, {0, 4}, {4, 0}), 2.0f, 1e-6f);  // Mirrored UVs count too.
    EXPECT_EQ(uv_density(t, {0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}), 0.0f);
    EXPECT_EQ(uv_density(Triangle{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 0}, {1, 0}, {0, 1}), 0.0f);
}

}  // namespace
}  // namespace glint
