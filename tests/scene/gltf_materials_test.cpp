// Materials and their textures (src/scene/gltf_materials.cpp): core factors and textures,
// samplers, the KHR_materials_* extensions, and images that cannot be read. Fixtures in
// tests/data/gltf/ (regenerate them with tests/data/make_fixtures.py).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

// --- Materials and textures -------------------------------------------------------------------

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
    // Each declared extension once, in file order, marked required and supported as it is.
    std::vector<std::string> listed;
    for (const ExtensionUse& e : gltf_extensions(fixture("material_extensions.gltf")))
        listed.push_back(e.name + (e.required ? " required" : " used") +
                         (e.supported ? " supported" : " unsupported"));
    EXPECT_EQ(listed,
              (std::vector<std::string>{
                  "KHR_materials_ior used supported", "KHR_materials_specular used supported",
                  "KHR_materials_transmission required supported",
                  "KHR_materials_volume used supported", "EXT_glint_unknown used unsupported"}));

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

/// A fixture whose every extension glint reads, loaded and checked for consistency.
Scene load_supported(const std::string& name) {
    const Scene s = load(name);
    expect_consistent(s);
    for (const ExtensionUse& e : s.stats.extensions) EXPECT_TRUE(e.supported) << e.name;
    return s;
}

TEST(GltfLoader, ClearcoatAndSheen) {
    const Scene s = load_supported("layered_materials.gltf");
    ASSERT_EQ(s.materials.size(), 4u);

    const Material& m = s.materials[0];
    EXPECT_FLOAT_EQ(m.clearcoat_factor, 0.75f);
    EXPECT_FLOAT_EQ(m.clearcoat_roughness_factor, 0.25f);
    EXPECT_FLOAT_EQ(m.clearcoat_normal_scale, 0.5f);
    EXPECT_TRUE(near(m.sheen_color_factor, glm::vec3(0.5f, 0.25f, 1.0f)));
    EXPECT_FLOAT_EQ(m.sheen_roughness_factor, 0.5f);
    // The data slots share the linear decoding (texture 0); the sheen colour is sRGB.
    for (const TextureRef* t : {&m.clearcoat_texture, &m.clearcoat_roughness_texture,
                                &m.clearcoat_normal_texture, &m.sheen_roughness_texture})
        EXPECT_EQ(t->texture, 0);
    EXPECT_EQ(m.sheen_color_texture.texture, 1);
    EXPECT_EQ(m.extensions,
              (std::vector<std::string>{"KHR_materials_clearcoat", "KHR_materials_sheen"}));

    // Out of [0, 1]: clamped, all named in one warning.
    const Material& clamped = s.materials[1];
    EXPECT_FLOAT_EQ(clamped.clearcoat_factor, 1.0f);
    EXPECT_FLOAT_EQ(clamped.clearcoat_roughness_factor, 0.0f);
    EXPECT_TRUE(near(clamped.sheen_color_factor, glm::vec3(1.0f, 0.5f, 0.0f)));
    EXPECT_FLOAT_EQ(clamped.sheen_roughness_factor, 1.0f);
    EXPECT_EQ(clamped.clearcoat_texture.texture, -1);
    const std::string file = fixture("layered_materials.gltf").string();
    EXPECT_EQ(s.warnings,
              (std::vector<std::string>{
                  file + ": material 1 'out_of_range': clearcoatFactor 2 clamped to 1, "
                         "clearcoatRoughnessFactor -0.5 clamped to 0, sheenColorFactor[0] 1.5 "
                         "clamped to 1, sheenColorFactor[2] -1 clamped to 0, "
                         "sheenRoughnessFactor 3 clamped to 1 (the range is [0, 1])"}));

    // The defaults: no coat, black sheen.
    const Material& coat_only = s.materials[2];
    EXPECT_FLOAT_EQ(coat_only.clearcoat_factor, 1.0f);
    EXPECT_FLOAT_EQ(coat_only.clearcoat_roughness_factor, 0.0f);
    EXPECT_FLOAT_EQ(coat_only.clearcoat_normal_scale, 1.0f);
    EXPECT_TRUE(near(coat_only.sheen_color_factor, glm::vec3(0.0f)));
    EXPECT_EQ(coat_only.normal_texture.texture, -1);
    // A coat normal map alone still gets tangents (of triangle 2's UVs: +X).
    for (uint32_t v : {s.triangles[2].x, s.triangles[2].y, s.triangles[2].z})
        EXPECT_TRUE(near(glm::vec3(s.tangents[v]), glm::vec3(1, 0, 0), 1e-5f)) << v;
}

TEST(GltfBadInput, LayerFactorsThatAreNoNumbersAreErrors) {
    expect_load_error("bad/clearcoat_factor_string.gltf",
                      "material 0 'layer': clearcoatFactor must be a finite number");
    expect_load_error("bad/sheen_color_length.gltf",
                      "material 0 'layer': sheenColorFactor must be an array of 3 numbers");
    expect_load_error("bad/anisotropy_rotation_string.gltf",
                      "material 0 'layer': anisotropyRotation must be a finite number");
    expect_load_error("bad/iridescence_thickness_string.gltf",
                      "material 0 'layer': iridescenceThicknessMaximum must be a finite number");
}

TEST(GltfLoader, Iridescence) {
    const Scene s = load_supported("iridescence.gltf");
    ASSERT_EQ(s.materials.size(), 3u);
    const Material& oil = s.materials[0];
    EXPECT_FLOAT_EQ(oil.iridescence_factor, 0.8f);
    EXPECT_FLOAT_EQ(oil.iridescence_ior, 1.45f);
    EXPECT_FLOAT_EQ(oil.iridescence_thickness_min, 150.0f);
    EXPECT_FLOAT_EQ(oil.iridescence_thickness_max, 650.0f);
    EXPECT_EQ(oil.iridescence_texture.texture, 0);  // Both linear: one decoding.
    EXPECT_EQ(oil.iridescence_thickness_texture.texture, 0);
    EXPECT_EQ(oil.extensions, std::vector<std::string>{"KHR_materials_iridescence"});
    const Material& thin = s.materials[1];
    EXPECT_FLOAT_EQ(thin.iridescence_ior, 1.3f);
    EXPECT_FLOAT_EQ(thin.iridescence_thickness_min, 100.0f);
    EXPECT_FLOAT_EQ(thin.iridescence_thickness_max, 400.0f);
    EXPECT_EQ(thin.iridescence_texture.texture, -1);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("iridescenceIor 0.5 is below 1; 1.3 used"), std::string::npos);
}

TEST(GltfLoader, Anisotropy) {
    const Scene s = load_supported("anisotropy.gltf");
    ASSERT_EQ(s.materials.size(), 3u);
    const Material& brushed = s.materials[0];
    EXPECT_FLOAT_EQ(brushed.anisotropy_strength, 0.6f);
    EXPECT_FLOAT_EQ(brushed.anisotropy_rotation, 1.25f);
    EXPECT_EQ(brushed.anisotropy_texture.texture, 0);  // Linear: the only decoding.
    EXPECT_EQ(brushed.extensions, std::vector<std::string>{"KHR_materials_anisotropy"});
    const Material& clamped = s.materials[1];
    EXPECT_FLOAT_EQ(clamped.anisotropy_strength, 1.0f);
    EXPECT_EQ(clamped.anisotropy_texture.texture, -1);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("anisotropyStrength 2 clamped to 1"), std::string::npos);
    // The direction is relative to the tangent: both get tangents, texture or not.
    ASSERT_EQ(s.tangents.size(), s.positions.size());
    for (const glm::vec4& t : s.tangents) EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-5f);
}

TEST(GltfLoader, DiffuseTransmissionAndDispersion) {
    const Scene s = load_supported("diffuse_transmission_dispersion.gltf");
    ASSERT_EQ(s.materials.size(), 9u);  // And the default material.

    const Material& leaf = s.materials[0];
    EXPECT_EQ(leaf.diffuse_transmission_factor, 0.75f);
    EXPECT_EQ(leaf.diffuse_transmission_color_factor, glm::vec3(1.0f, 0.5f, 0.25f));
    // The strength texture is data (linear), the colour texture sRGB: two decodings.
    EXPECT_EQ(leaf.diffuse_transmission_texture.texture, 0);
    EXPECT_EQ(leaf.diffuse_transmission_color_texture.texture, 1);
    ASSERT_EQ(s.textures.size(), 2u);
    EXPECT_TRUE(near(s.images[s.textures[0].image].at(0, 0), glm::vec4(0.2f, 0.4f, 0.6f, 0.8f)));
    EXPECT_TRUE(near(s.images[s.textures[1].image].at(0, 0),
                     glm::vec4(srgb_to_linear(51), srgb_to_linear(102), srgb_to_linear(153), 0.8f),
                     1e-5f));
    EXPECT_EQ(leaf.dispersion, 0.0f);
    EXPECT_EQ(leaf.extensions, std::vector<std::string>{"KHR_materials_diffuse_transmission"});

    // Defaults: white, no textures.
    const Material& paper = s.materials[1];
    EXPECT_EQ(paper.diffuse_transmission_factor, 1.0f);
    EXPECT_EQ(paper.diffuse_transmission_color_factor, glm::vec3(1.0f));
    EXPECT_EQ(paper.diffuse_transmission_texture.texture, -1);
    EXPECT_EQ(paper.diffuse_transmission_color_texture.texture, -1);

    // Out of [0, 1]: clamped, named in one warning (below).
    const Material& clamped = s.materials[2];
    EXPECT_EQ(clamped.diffuse_transmission_factor, 1.0f);
    EXPECT_EQ(clamped.diffuse_transmission_color_factor, glm::vec3(1.0f, 0.5f, 0.0f));

    const Material& prism = s.materials[3];
    EXPECT_EQ(prism.dispersion, 0.5f);
    EXPECT_FALSE(prism.thin_walled());
    EXPECT_EQ(prism.diffuse_transmission_factor, 0.0f);
    EXPECT_EQ(prism.extensions,
              (std::vector<std::string>{"KHR_materials_dispersion", "KHR_materials_volume"}));
    // Negative, past float's range, not a number: 0, each with a warning.
    for (std::size_t i : {4u, 5u, 6u}) EXPECT_EQ(s.materials[i].dispersion, 0.0f) << i;

    // Both are excluded beside unlit.
    const Material& unlit = s.materials[7];
    EXPECT_TRUE(unlit.unlit);
    EXPECT_EQ(unlit.diffuse_transmission_factor, 0.0f);
    EXPECT_EQ(unlit.dispersion, 0.0f);
    EXPECT_EQ(unlit.extensions, std::vector<std::string>{"KHR_materials_unlit"});

    const Material& fallback = s.materials[8];
    EXPECT_EQ(fallback.diffuse_transmission_factor, 0.0f);
    EXPECT_EQ(fallback.diffuse_transmission_color_factor, glm::vec3(1.0f));
    EXPECT_EQ(fallback.dispersion, 0.0f);

    const std::string file = fixture("diffuse_transmission_dispersion.gltf").string();
    const std::string dispersion = ": KHR_materials_dispersion dispersion ";
    EXPECT_EQ(
        s.warnings,
        (std::vector<std::string>{
            file + ": material 2 'out_of_range': diffuseTransmissionFactor 1.5 clamped to "
                   "1, diffuseTransmissionColorFactor[0] 2 clamped to 1, "
                   "diffuseTransmissionColorFactor[2] -1 clamped to 0 (the range is [0, 1])",
            file + ": material 4 'negative'" + dispersion +
                "-0.25 is not a finite number >= 0; 0 used",
            file + ": material 5 'huge'" + dispersion + "1e+39 is not a finite number >= 0; 0 used",
            file + ": material 6 'word'" + dispersion + "must be a number >= 0; 0 used",
            file + ": material 7 'unlit_translucent': KHR_materials_diffuse_transmission is "
                   "ignored beside KHR_materials_unlit (the extensions exclude each other)",
            file + ": material 7 'unlit_translucent': KHR_materials_dispersion is ignored "
                   "beside KHR_materials_unlit (the extensions exclude each other)"}));
}

TEST(GltfLoader, VolumeValuesOutsideTheSchemaWarnAndFallBack) {
    const Scene s = load_supported("bad_volumes.gltf");
    ASSERT_EQ(s.materials.size(), 5u);                     // And the default material.
    EXPECT_EQ(s.materials[0].attenuation_distance, 0.0f);  // No absorption.
    EXPECT_EQ(s.materials[1].attenuation_distance, 0.0f);
    EXPECT_EQ(s.materials[2].attenuation_color, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_FLOAT_EQ(s.materials[3].attenuation_distance, 0.5f);
    EXPECT_EQ(s.materials[3].attenuation_color, glm::vec3(0.25f, 0.5f, 1.0f));
    for (int i = 0; i < 4; ++i) EXPECT_FALSE(s.materials[std::size_t(i)].thin_walled());
    const std::string file = fixture("bad_volumes.gltf").string();
    EXPECT_EQ(s.warnings,
              (std::vector<std::string>{
                  file + ": material 0 'negative': KHR_materials_volume attenuationDistance -2 "
                         "is not > 0; no absorption",
                  file + ": material 1 'zero': KHR_materials_volume attenuationDistance 0 is "
                         "not > 0; no absorption",
                  file + ": material 2 'bright': attenuationColor[0] 1.5 clamped to 1, "
                         "attenuationColor[2] -0.5 clamped to 0 (the range is [0, 1])"}));
}

TEST(GltfLoader, SpecularGlossiness) {
    const Scene s = load_supported("specular_glossiness.gltf");
    ASSERT_EQ(s.materials.size(), 4u);

    // The diffuse is the base colour; specular and glossiness wait for the shading point.
    const Material& m = s.materials[0];
    ASSERT_TRUE(m.specular_glossiness);
    EXPECT_TRUE(near(m.base_color_factor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f)));
    EXPECT_EQ(m.base_color_texture.texture, 0);
    EXPECT_EQ(m.specular_glossiness->specular_glossiness_texture.texture, 0);  // sRGB too.
    EXPECT_TRUE(near(m.specular_glossiness->specular_factor, glm::vec3(1.0f, 0.5f, 0.25f)));
    EXPECT_FLOAT_EQ(m.specular_glossiness->glossiness_factor, 0.75f);
    // pbrMetallicRoughness and KHR_materials_ior give way.
    EXPECT_EQ(m.metallic_factor, 0.0f);
    EXPECT_FLOAT_EQ(m.roughness_factor, 0.25f);
    EXPECT_EQ(m.metallic_roughness_texture.texture, -1);
    EXPECT_EQ(m.ior, 1.5f);
    ASSERT_EQ(s.textures.size(), 1u);
    ASSERT_EQ(s.images.size(), 1u);
    // Decoded as sRGB: the colour channels are linearized, alpha (glossiness) is not.
    EXPECT_TRUE(near(s.images[0].at(0, 0),
                     glm::vec4(srgb_to_linear(51), srgb_to_linear(102), srgb_to_linear(153), 0.8f),
                     1e-5f));
    EXPECT_EQ(m.extensions, (std::vector<std::string>{"KHR_materials_pbrSpecularGlossiness"}));

    const Material& d = s.materials[1];
    ASSERT_TRUE(d.specular_glossiness);
    EXPECT_TRUE(near(d.base_color_factor, glm::vec4(1.0f)));
    EXPECT_TRUE(near(d.specular_glossiness->specular_factor, glm::vec3(1.0f)));
    EXPECT_EQ(d.specular_glossiness->glossiness_factor, 1.0f);
    EXPECT_EQ(d.specular_glossiness->specular_glossiness_texture.texture, -1);
    EXPECT_EQ(d.roughness_factor, 0.0f);

    const Material& c = s.materials[2];
    EXPECT_TRUE(near(c.base_color_factor, glm::vec4(1.0f)));
    EXPECT_EQ(c.specular_glossiness->glossiness_factor, 0.0f);
    EXPECT_FALSE(s.materials[3].specular_glossiness);  // The default material.
    const std::string file = fixture("specular_glossiness.gltf").string();
    EXPECT_EQ(s.warnings, (std::vector<std::string>{
                              file + ": material 0 'spec_gloss': KHR_materials_ior is ignored "
                                     "beside KHR_materials_pbrSpecularGlossiness (the extensions "
                                     "exclude each other)",
                              file + ": material 2 'out_of_range': diffuseFactor[3] 2 clamped "
                                     "to 1, glossinessFactor -1 clamped to 0 (the range is [0, "
                                     "1])"}));
}

// The metallic-roughness extensions' specifications exclude them beside specular-glossiness
// and unlit: such a material keeps the excluding model, and each ignored extension is named.
TEST(GltfMaterials, ExtensionsExcludedBesideUnlitOrSpecularGlossinessAreIgnoredWithAWarning) {
    const Scene s = load_supported("excluded_extensions.gltf");
    ASSERT_EQ(s.materials.size(), 4u);  // And the default material.
    const Material& unlit = s.materials[0];
    EXPECT_TRUE(unlit.unlit);
    EXPECT_EQ(unlit.clearcoat_factor, 0.0f);
    EXPECT_TRUE(near(unlit.sheen_color_factor, glm::vec3(0.0f)));
    const Material& sg = s.materials[1];
    ASSERT_TRUE(sg.specular_glossiness);
    EXPECT_TRUE(near(sg.base_color_factor, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)));
    EXPECT_EQ(sg.clearcoat_factor, 0.0f);
    EXPECT_EQ(sg.transmission_factor, 0.0f);
    const Material& both = s.materials[2];
    EXPECT_TRUE(both.unlit);
    ASSERT_TRUE(both.specular_glossiness);  // Not excluded by unlit: it gives the colour.
    EXPECT_TRUE(near(both.base_color_factor, glm::vec4(0.25f, 0.5f, 1.0f, 1.0f)));
    EXPECT_EQ(both.ior, 1.5f);
    const std::string file = fixture("excluded_extensions.gltf").string();
    const std::string tail = " (the extensions exclude each other)";
    EXPECT_EQ(s.warnings,
              (std::vector<std::string>{
                  file +
                      ": material 0 'unlit_coated': KHR_materials_clearcoat is ignored beside "
                      "KHR_materials_unlit" +
                      tail,
                  file +
                      ": material 0 'unlit_coated': KHR_materials_sheen is ignored beside "
                      "KHR_materials_unlit" +
                      tail,
                  file +
                      ": material 1 'spec_gloss_coated': KHR_materials_clearcoat is ignored "
                      "beside KHR_materials_pbrSpecularGlossiness" +
                      tail,
                  file +
                      ": material 1 'spec_gloss_coated': KHR_materials_transmission is "
                      "ignored beside KHR_materials_pbrSpecularGlossiness" +
                      tail,
                  file +
                      ": material 2 'unlit_spec_gloss': KHR_materials_ior is ignored beside "
                      "KHR_materials_unlit" +
                      tail}));
}

// --- Unreadable images: the texture is dropped, the geometry kept ---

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

// --- Bad-input corpus: material extensions ---

TEST(GltfBadInput, TextureIndexBeyondIntInAMaterialExtension) {
    expect_load_error("bad/extension_texture_index_huge.gltf",
                      "material 0: texture 2147483647 does not exist");
}

}  // namespace
}  // namespace glint
