// Which image a texture uses (src/scene/gltf_textures.cpp): EXT_texture_webp and
// EXT_texture_avif images, the core source as their fallback, and KHR_texture_basisu, whose KTX2
// images glint cannot decode. Fixtures in tests/data/gltf/ (regenerate them with
// tests/data/make_texture_fixtures.py): a quad whose material 0 has one 2x2 base-colour texture.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

/// The base-colour image of material 0 (and a failure when it has none).
const RgbaImage& base_color_image(const Scene& s) {
    const int t = s.materials.at(0).base_color_texture.texture;
    EXPECT_GE(t, 0);
    return s.images.at(s.textures.at(std::max(t, 0)).image);
}

/// Texel i is the sRGB-encoded bytes (r, g, b) decoded to linear, with linear alpha a / 255.
::testing::AssertionResult texel_is(const RgbaImage& img, int i, int r, int g, int b, int a,
                                    float tol = 1e-4f) {
    const glm::vec4 expected(srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), a / 255.0f);
    return near(img.pixels.at(i), expected, tol);
}

// The extension images hold (200,100,50) (10,250,90) / (0,0,255) (255,255,255), opaque; the PNG
// fallbacks are all (0,128,0).

TEST(GltfTextures, WebpOnly) {
    const Scene s = load("tex_webp.gltf");
    expect_quad(s);
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    const std::vector<ExtensionUse> declared = gltf_extensions(fixture("tex_webp.gltf"));
    EXPECT_TRUE(std::any_of(declared.begin(), declared.end(), [](const ExtensionUse& e) {
        return e.name == "EXT_texture_webp" && e.supported;
    }));
    const RgbaImage& img = base_color_image(s);
    ASSERT_EQ(img.width, 2);
    EXPECT_TRUE(texel_is(img, 0, 200, 100, 50, 255));
    EXPECT_TRUE(texel_is(img, 1, 10, 250, 90, 255));
    EXPECT_TRUE(texel_is(img, 2, 0, 0, 255, 255));
}

TEST(GltfTextures, WebpIsPreferredToItsPngFallback) {
    const Scene s = load("tex_webp_fallback.gltf");
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    EXPECT_TRUE(texel_is(base_color_image(s), 0, 200, 100, 50, 255));
    EXPECT_EQ(s.images.size(), 1u);  // The fallback is not decoded.
}

TEST(GltfTextures, WebpAlphaIsStraight) {
    // (200,100,50) at alpha 128, (10,250,90) at 64, (30,60,90) at 0. OpenImageIO premultiplies
    // them in 8 bits, to (100,50,25), (3,63,23) and black; divided out again they are the nearest
    // 8-bit levels below, and the colour under zero alpha is lost (image_io_test has the bound).
    const Scene s = load("tex_webp_alpha.gltf");
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    const RgbaImage& img = base_color_image(s);
    EXPECT_TRUE(texel_is(img, 0, 199, 100, 50, 128));
    EXPECT_TRUE(texel_is(img, 1, 12, 251, 92, 64));
    EXPECT_TRUE(texel_is(img, 2, 0, 0, 0, 0));
}

TEST(GltfBadInput, CorruptWebpFallsBackToPng) {
    const std::string name = "warn_corrupt_webp_fallback.gltf";
    const Scene s = load("bad/" + name);
    expect_quad(s);
    expect_one_warning(s, name,
                       "texture 0: EXT_texture_webp image 0 'corrupt.webp': cannot decode");
    EXPECT_TRUE(contains(s.warnings[0], "; fallback image 1 used")) << s.warnings[0];
    EXPECT_TRUE(texel_is(base_color_image(s), 0, 0, 128, 0, 255));
}

TEST(GltfBadInput, CorruptWebpWithoutFallbackIsIgnored) {
    expect_untextured_quad("warn_corrupt_webp.gltf",
                           "texture 0: EXT_texture_webp image 0 'corrupt.webp': cannot decode");
    const Scene s = load("bad/warn_corrupt_webp.gltf");
    EXPECT_TRUE(contains(s.warnings.at(0), "; no fallback source; texture ignored"));
}

// The AVIF image is grey (200, 50 / 100, 255) at alpha 128, 64 / 0, 255, at quality 100: within
// two levels of its PNG.

void expect_grey_avif(const std::string& name) {
    SCOPED_TRACE(name);
    const Scene s = load(name);
    expect_quad(s);
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    const RgbaImage& img = base_color_image(s);
    ASSERT_EQ(img.width, 2);
    ASSERT_EQ(img.height, 2);
    const int grey[4] = {200, 50, 100, 255}, alpha[4] = {128, 64, 0, 255};
    for (int i = 0; i < 4; ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(img.pixels[i][c], srgb_to_linear(std::max(grey[i] - 2, 0))) << i;
            EXPECT_LE(img.pixels[i][c], srgb_to_linear(std::min(grey[i] + 2, 255))) << i;
        }
        EXPECT_NEAR(img.pixels[i].a * 255.0f, alpha[i], 2.0f) << i;
    }
}

TEST(GltfTextures, AvifFromAFile) {
    expect_grey_avif("tex_avif.gltf");
}

TEST(GltfTextures, AvifEmbeddedInAGlb) {
    expect_grey_avif("tex_avif.glb");
}

TEST(GltfTextures, AvifInADataUri) {
    expect_grey_avif("tex_avif_datauri.gltf");
}

TEST(GltfTextures, BasisuUsesTheFallbackWithOneLine) {
    const Scene s = load("tex_basisu_fallback.gltf");
    expect_quad(s);
    ASSERT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
    EXPECT_EQ(s.warnings[0], fixture("tex_basisu_fallback.gltf").string() +
                                 ": texture 0: KHR_texture_basisu image 0 is KTX2, which glint "
                                 "cannot decode (no KTX2 decoder); fallback image 1 used");
    EXPECT_TRUE(texel_is(base_color_image(s), 0, 0, 128, 0, 255));
    EXPECT_EQ(s.images.size(), 1u);
}

TEST(GltfBadInput, ImageBufferViewPastItsBufferIsAnError) {
    expect_bad_input("image_view_past_buffer.glb",
                     "bufferView 4 (bytes 1100 + 973) runs past the end of buffer 0 (1116 bytes)");
}

TEST(GltfBadInput, BasisuRequiredWithoutFallbackIsAnError) {
    expect_bad_input("basisu_required_no_fallback.gltf",
                     "texture 0: KHR_texture_basisu image 0 is KTX2, which glint cannot decode "
                     "(it has no KTX2 decoder), and the texture has no fallback source");
}

TEST(GltfBadInput, BasisuUsedWithoutFallbackIsIgnored) {
    expect_untextured_quad("warn_basisu_no_fallback.gltf",
                           "texture 0: KHR_texture_basisu image 0 is KTX2, which glint cannot "
                           "decode (no KTX2 decoder); no fallback source; texture ignored");
}

/// texture_order.gltf loaded with its images decoded on `threads` threads.
Scene load_texture_order(int threads) {
    LoadOptions options;
    options.threads = threads;
    return load("texture_order.gltf", options);
}

TEST(GltfTextures, ImagesComeInTheOrderTheMaterialsMeetThem) {
    // Materials meet image 2 as colour, then as data, then 3 (missing), 0, 4 (corrupt), 1;
    // the images are decoded ahead of that pass, all at once.
    const Scene s = load_texture_order(2);
    ASSERT_EQ(s.images.size(), 4u);
    const float c = srgb_to_linear(200), d = 200.0f / 255.0f;
    EXPECT_TRUE(near(s.images[0].pixels.at(0), glm::vec4(0, 0, c, 1), 1e-4f));
    EXPECT_TRUE(near(s.images[1].pixels.at(0), glm::vec4(0, 0, d, 1), 1e-4f));
    EXPECT_TRUE(near(s.images[2].pixels.at(0), glm::vec4(c, 0, 0, 1), 1e-4f));
    EXPECT_TRUE(near(s.images[3].pixels.at(0), glm::vec4(0, d, 0, 1), 1e-4f));
    ASSERT_EQ(s.materials.size(), 4u);  // The three, and the default.
    auto image_of = [&](const TextureRef& t) {
        return t.texture < 0 ? -1 : int(s.textures.at(std::size_t(t.texture)).image);
    };
    EXPECT_EQ(image_of(s.materials[0].base_color_texture), 0);
    EXPECT_EQ(image_of(s.materials[0].metallic_roughness_texture), 1);
    EXPECT_EQ(image_of(s.materials[1].base_color_texture), -1);
    EXPECT_EQ(image_of(s.materials[1].emissive_texture), 2);
    EXPECT_EQ(image_of(s.materials[2].normal_texture), -1);
    EXPECT_EQ(image_of(s.materials[2].occlusion_texture), 3);
    ASSERT_EQ(s.warnings.size(), 2u) << ::testing::PrintToString(s.warnings);
    EXPECT_TRUE(contains(s.warnings[0], "image 3 'texture_order_missing.png': file not found"))
        << s.warnings[0];
    EXPECT_TRUE(contains(s.warnings[1], "image 4: cannot decode image")) << s.warnings[1];
}

TEST(GltfTextures, TheSceneDoesNotDependOnTheDecodingThreads) {
    const Scene one = load_texture_order(1);
    for (int threads : {2, 3, 8}) {
        const Scene many = load_texture_order(threads);
        EXPECT_EQ(many.warnings, one.warnings) << threads << " threads";
        ASSERT_EQ(many.images.size(), one.images.size()) << threads << " threads";
        for (std::size_t i = 0; i < one.images.size(); ++i) {
            EXPECT_EQ(many.images[i].pixels, one.images[i].pixels) << "image " << i;
            EXPECT_EQ(many.mip_levels[i].size(), one.mip_levels[i].size()) << "image " << i;
        }
    }
}

}  // namespace
}  // namespace glint
