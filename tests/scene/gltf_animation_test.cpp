// Animations at a time (LoadOptions::anim_time) on animated.gltf and bad/anim_*.gltf: see
// animated_document() in tests/data/make_fixtures.py for what each animation does.

#include <gtest/gtest.h>

#include <cmath>

#include "gltf_test_helpers.h"

namespace glint {
namespace {

LoadOptions at(double t, const std::string& animation = "") {
    LoadOptions o;
    o.anim_time = t;
    o.animation = animation;
    return o;
}

// Placements in depth-first order: mover (vertices 0-2), spinner (3-5), morpher (6-8).
constexpr std::size_t mover = 0, spinner = 3;

TEST(GltfAnimation, WithoutATimeTheNodesKeepTheirOwnTransforms) {
    const Scene s = load("animated.gltf");
    EXPECT_TRUE(near(s.positions[mover], {1, 2, 3}));
    EXPECT_TRUE(near(s.positions[spinner + 1], {-1, 0, 0}));
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_TRUE(near(glm::vec3(s.cameras[0].to_world[3]), {0, 0, 5}));
}

TEST(GltfAnimation, AtTimeZeroFirstKeysEqualToTheNodesChangeNothing) {
    const Scene plain = load("animated.gltf");
    for (const char* which : {"0", "1", "2", "3", "all"}) {
        const Scene posed = load("animated.gltf", at(0.0, which));
        EXPECT_EQ(posed.positions, plain.positions) << which;
        EXPECT_EQ(posed.normals, plain.normals) << which;
        EXPECT_EQ(posed.cameras[0].to_world, plain.cameras[0].to_world) << which;
    }
}

TEST(GltfAnimation, TranslationLinearAndScaleStep) {
    // t = 2: half-way from (3, 2, 3) at 1 s to (3, 6, 3) at 3 s; scale 2 since 1 s.
    const Scene s = load("animated.gltf", at(2.0));
    EXPECT_TRUE(near(s.positions[mover], {3, 4, 3}));
    EXPECT_TRUE(near(s.positions[mover + 1], {5, 4, 3}));
    EXPECT_TRUE(near(s.positions[mover + 2], {3, 6, 3}));
    // Just before the scale's second key: still 1.
    const Scene before = load("animated.gltf", at(0.5));
    EXPECT_TRUE(near(before.positions[mover], {2, 2, 3}));
    EXPECT_TRUE(near(before.positions[mover + 1], {3, 2, 3}));
}

TEST(GltfAnimation, QuantizedRotationSlerps) {
    // Normalized shorts; 45 degrees about +Z at 0.5 s turns (1, 0, 0) to (h, h, 0).
    const Scene s = load("animated.gltf", at(0.5, "spin"));
    const float h = std::sqrt(0.5f);
    EXPECT_TRUE(near(s.positions[spinner + 1], {-2 + h, h, 0}, 1e-4f));
    EXPECT_TRUE(near(s.normals[spinner], {0, 0, 1}, 1e-5f));
    // Only 'spin' plays: the mover stays.
    EXPECT_TRUE(near(s.positions[mover], {1, 2, 3}));
}

TEST(GltfAnimation, AllPlaysEveryAnimationAtOnce) {
    const Scene s = load("animated.gltf", at(2.0, "all"));
    EXPECT_TRUE(near(s.positions[mover], {3, 4, 3}));
    EXPECT_TRUE(near(s.positions[spinner + 1], {-2, 1, 0}, 1e-4f));  // Clamped at 90 degrees.
    EXPECT_TRUE(near(glm::vec3(s.cameras[0].to_world[3]), {0, 0, 10}));
    // The same time with only animation 0: the spinner and the camera stay.
    const Scene one = load("animated.gltf", at(2.0));
    EXPECT_TRUE(near(one.positions[spinner + 1], {-1, 0, 0}));
    EXPECT_TRUE(near(glm::vec3(one.cameras[0].to_world[3]), {0, 0, 5}));
}

TEST(GltfAnimation, ACameraFollowsItsAnimatedNode) {
    // CUBICSPLINE with flat tangents, half-way from z = 5 to z = 10: h00 5 + h01 10 = 7.5.
    const Scene s = load("animated.gltf", at(1.0, "dolly"));
    EXPECT_TRUE(near(glm::vec3(s.cameras[0].to_world[3]), {0, 0, 7.5f}));
    EXPECT_TRUE(
        near(glm::vec3(load("animated.gltf", at(9.0, "2")).cameras[0].to_world[3]), {0, 0, 10}));
}

TEST(GltfAnimation, InfoDescribesEachAnimation) {
    const Scene s = load("animated.gltf");
    ASSERT_EQ(s.animations.size(), 4u);
    EXPECT_EQ(s.animations[0].name, "slide");
    EXPECT_EQ(s.animations[0].duration, 3.0);
    EXPECT_EQ(s.animations[0].channels, 2u);
    EXPECT_EQ(s.animations[0].targets, "1 node: translation, scale");
    EXPECT_EQ(s.animations[1].targets, "1 node: rotation");
    EXPECT_EQ(s.animations[2].duration, 2.0);
    EXPECT_EQ(s.animations[3].targets, "1 node: weights");
    EXPECT_TRUE(s.animations[3].problem.empty());
}

TEST(GltfAnimation, AnAnimationThatDoesNotExistListsThoseThatDo) {
    const std::string known =
        "(the file has animation 0 'slide', animation 1 'spin', animation 2 'dolly', "
        "animation 3 'morph')";
    expect_load_error("animated.gltf", "animation 'walk' does not exist " + known, at(1, "walk"));
    expect_load_error("animated.gltf", "animation '4' does not exist", at(1, "4"));
    expect_load_error("triangle_datauri.gltf",
                      "animation '0' does not exist (the file has no animations)", at(1));
}

TEST(GltfAnimation, BadKeyframesAreFatalWhenPlayed) {
    const std::string slide = "animation 0 'slide' channel 0";
    expect_load_error("bad/anim_nan_input.gltf",
                      slide + " sampler 0: input time 1 is nan, not a finite number", at(1));
    expect_load_error("bad/anim_infinite_output.gltf",
                      slide + " sampler 0: output value 3 is inf, not a finite number", at(1));
    expect_load_error("bad/anim_input_not_increasing.gltf",
                      slide +
                          " sampler 0: input times are not strictly increasing (key 2 at 1 s "
                          "after 1 s)",
                      at(1));
    expect_load_error("bad/anim_cubic_count.gltf",
                      slide +
                          " sampler 0: output has 3 values for 3 keys; CUBICSPLINE needs 3 "
                          "per key (in-tangent, value, out-tangent)",
                      at(1));
    expect_load_error("bad/anim_linear_count.gltf",
                      slide + " sampler 0: output has 3 values for 2 keys; it needs 1 per key",
                      at(1));
    expect_load_error("bad/anim_target_node_missing.gltf",
                      slide + ": target node 99 does not exist", at(1));
    expect_load_error("bad/anim_sampler_missing.gltf", slide + ": sampler 7 does not exist", at(1));
    expect_load_error("bad/anim_matrix_node.gltf",
                      slide +
                          ": target node 0 has a matrix (glTF: an animated node must use "
                          "translation, rotation and scale)",
                      at(1));
    expect_load_error("bad/anim_weights_count.gltf",
                      "animation 3 'morph' channel 0 sampler 0: output has 3 weights, not a "
                      "multiple of the target's 2 morph targets",
                      at(1, "morph"));
}

TEST(GltfAnimation, BadKeyframesOnlyWarnWhenNotPlayed) {
    for (const char* name : {"bad/anim_nan_input.gltf", "bad/anim_matrix_node.gltf"}) {
        const Scene s = load(name);
        // The broken animation's warning, then the note that no animation was played.
        ASSERT_EQ(s.warnings.size(), 2u) << name;
        EXPECT_TRUE(contains(s.warnings[0], "animation 0 'slide' channel 0"));
        EXPECT_TRUE(contains(s.warnings[0], "; the animation cannot be played"));
        EXPECT_TRUE(contains(s.warnings[1], "animations not played (no animation time asked for)"));
        EXPECT_FALSE(s.animations[0].problem.empty());
        // Another animation of the file still plays.
        const Scene spun = load(name, at(1.0, "spin"));
        EXPECT_TRUE(near(spun.positions[spinner + 1], {-2, 1, 0}, 1e-4f));
    }
}

TEST(GltfAnimation, AnUnknownPathIsIgnoredWithAWarning) {
    const Scene s = load("bad/warn_anim_unknown_path.gltf", at(2.0));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_TRUE(contains(s.warnings[0],
                         "animation 0 'slide' channel 1: unknown target path "
                         "'colour'; ignored"));
    EXPECT_TRUE(near(s.positions[mover + 1], {4, 4, 3}));  // Translated, not scaled.
    EXPECT_EQ(s.animations[0].channels, 2u);
    EXPECT_EQ(s.animations[0].targets, "1 node: translation");
}

// Two channels (each with a node, which tinygltf needs) point at a material the file does not
// have: one warning for the pointer, and the rest of the animation plays.
TEST(GltfAnimation, PointersToWhatDoesNotExistAreIgnoredWithOneWarning) {
    const Scene s = load("bad/warn_anim_pointer.gltf", at(2.0, "all"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_TRUE(contains(s.warnings[0],
                         "animation 0 'slide' channel 2: KHR_animation_pointer "
                         "'/materials/0/emissiveFactor' names material 0, which does not exist; "
                         "ignored"))
        << s.warnings[0];
    EXPECT_TRUE(near(s.positions[mover], {3, 4, 3}));
}

// KHR_animation_pointer (animation_pointer.gltf, see pointer_document() in make_fixtures.py):
// halfway through, every animated property is halfway between its keys.
TEST(GltfAnimation, PointersAnimateNodesMeshesMaterialsCamerasAndLights) {
    const Scene rest = load("animation_pointer.gltf", at(0.0));
    const Scene s = load("animation_pointer.gltf", at(0.5));
    // Unsupported or dangling pointers: one warning each, naming the pointer.
    ASSERT_EQ(s.warnings.size(), 2u) << ::testing::PrintToString(s.warnings);
    EXPECT_TRUE(contains(s.warnings[0],
                         "'/materials/0/doubleSided' is not a property glint "
                         "animates; ignored"))
        << s.warnings[0];
    EXPECT_TRUE(contains(s.warnings[1],
                         "'/nodes/9/translation' names node 9, which does not "
                         "exist; ignored"))
        << s.warnings[1];
    // Node 0 moved by (1,0,0) and its mesh morphed by weight 0.5 of (0,0,1).
    EXPECT_TRUE(near(rest.positions[0], {0, 0, 0}));
    EXPECT_TRUE(near(s.positions[0], {1, 0, 0.5f}));
    const Material& glow = s.materials[0];
    EXPECT_TRUE(near(glow.base_color_factor, {0.5f, 0.75f, 1, 1}));
    EXPECT_TRUE(near(glow.emissive_factor, {0.5f, 0.25f, 0}));
    EXPECT_FLOAT_EQ(glow.emissive_strength, 3.0f);
    EXPECT_FLOAT_EQ(rest.materials[0].emissive_strength, 1.0f);
    // KHR_texture_transform's offset is the third column of the UV map.
    const TextureRef& tex = s.materials[1].base_color_texture;
    ASSERT_GE(tex.texture, 0);
    EXPECT_TRUE(near(tex.transform({0, 0}), {0.25f, 0.125f}));
    EXPECT_TRUE(near(rest.materials[1].base_color_texture.transform({0, 0}), {0, 0}));
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_FLOAT_EQ(s.cameras[0].yfov, 1.0f);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_FLOAT_EQ(s.lights[0].intensity, 20.0f);
    EXPECT_TRUE(near(s.lights[0].color, {1, 0.5f, 0.5f}));
    EXPECT_EQ(s.animations[0].targets,
              "1 node: translation; 8 pointers: /meshes/0/weights, "
              "/materials/0/pbrMetallicRoughness/baseColorFactor, /materials/0/emissiveFactor, "
              "/materials/0/extensions/KHR_materials_emissive_strength/emissiveStrength, "
              "/materials/1/pbrMetallicRoughness/baseColorTexture/extensions/"
              "KHR_texture_transform/offset, /cameras/0/perspective/yfov, "
              "/extensions/KHR_lights_punctual/lights/0/intensity, "
              "/extensions/KHR_lights_punctual/lights/0/color");
}

// A sequence re-reads the materials a pointer animates at each pose, and still matches a fresh
// load bit for bit, textures decoded once.
TEST(GltfAnimation, ReposingFollowsAnimatedMaterials) {
    AnimatedGltf animated(fixture("animation_pointer.gltf"), at(0.0));
    for (const double t : {0.25, 0.75, 0.5}) {
        SCOPED_TRACE(t);
        animated.pose(t);
        const Scene fresh = load("animation_pointer.gltf", at(t));
        const Scene& posed = animated.scene();
        ASSERT_EQ(posed.materials.size(), fresh.materials.size());
        for (std::size_t m = 0; m < posed.materials.size(); ++m) {
            EXPECT_EQ(posed.materials[m].base_color_factor, fresh.materials[m].base_color_factor);
            EXPECT_EQ(posed.materials[m].emissive_strength, fresh.materials[m].emissive_strength);
            EXPECT_EQ(posed.materials[m].base_color_texture.uv_row0,
                      fresh.materials[m].base_color_texture.uv_row0);
        }
        EXPECT_EQ(posed.images.size(), 1u);
        EXPECT_EQ(posed.textures.size(), fresh.textures.size());
        EXPECT_EQ(posed.positions, fresh.positions);
        EXPECT_EQ(posed.lights[0].intensity, fresh.lights[0].intensity);
        EXPECT_EQ(posed.warnings, fresh.warnings);
    }
}

// A sequence's AnimatedGltf, posed forwards, backwards and past the end, must hold exactly the
// scene a fresh load at that time gives (the frames' byte-identity rests on it), on
// scenes/animated.gltf: a skin, a morph, STEP and LINEAR tracks, and a moving light.
TEST(GltfAnimation, ReposingGivesExactlyTheSceneOfAFreshLoad) {
    const auto file = std::filesystem::path(GLINT_SOURCE_DIR) / "scenes" / "animated.gltf";
    AnimatedGltf animated(file, at(0.0));
    const std::vector<glm::vec3> rest = animated.scene().positions;
    for (const double t : {0.3, 0.75, 1.7, 0.3, 2.5, 0.0}) {
        SCOPED_TRACE(t);
        animated.pose(t);
        const Scene& posed = animated.scene();
        const Scene fresh = load_gltf(file, at(t));
        EXPECT_EQ(posed.positions, fresh.positions);
        EXPECT_EQ(posed.normals, fresh.normals);
        EXPECT_EQ(posed.tangents, fresh.tangents);
        EXPECT_EQ(posed.triangles, fresh.triangles);
        EXPECT_EQ(posed.triangle_materials, fresh.triangle_materials);
        EXPECT_EQ(posed.triangle_uv_density, fresh.triangle_uv_density);
        EXPECT_EQ(posed.bounds.lo, fresh.bounds.lo);
        EXPECT_EQ(posed.bounds.hi, fresh.bounds.hi);
        ASSERT_EQ(posed.lights.size(), 1u);
        EXPECT_EQ(posed.lights[0].position, fresh.lights[0].position);
        ASSERT_EQ(posed.cameras.size(), 1u);
        EXPECT_EQ(posed.cameras[0].to_world, fresh.cameras[0].to_world);
        EXPECT_EQ(posed.stats.primitives, fresh.stats.primitives);
        EXPECT_EQ(posed.stats.poses.size(), fresh.stats.poses.size());
        EXPECT_EQ(posed.warnings, fresh.warnings);
        EXPECT_EQ(posed.materials.size(), fresh.materials.size());
        // The pose really moves the geometry, except at t = 0 (the rest pose).
        EXPECT_EQ(posed.positions == rest, t == 0.0);
    }
}

// A render of one pose frees the file and the decoded meshes before building its BVH; the scene
// it keeps is the pose's, whole.
TEST(GltfAnimation, ForgettingLaterPosesKeepsTheScene) {
    const auto file = std::filesystem::path(GLINT_SOURCE_DIR) / "scenes" / "animated.gltf";
    AnimatedGltf animated(file, at(0.75));
    animated.forget_poses();
    const Scene fresh = load_gltf(file, at(0.75));
    const Scene& kept = animated.scene();
    EXPECT_EQ(kept.positions, fresh.positions);
    EXPECT_EQ(kept.normals, fresh.normals);
    EXPECT_EQ(kept.triangles, fresh.triangles);
    EXPECT_EQ(kept.triangle_materials, fresh.triangle_materials);
    EXPECT_EQ(kept.materials.size(), fresh.materials.size());
    ASSERT_EQ(kept.lights.size(), 1u);
    EXPECT_EQ(kept.lights[0].position, fresh.lights[0].position);
    EXPECT_EQ(kept.warnings, fresh.warnings);
}

// Only what moves is placed again: of the floor, the column, the ball and the box, a pose
// 0.1 s later moves the column (its joints) and the ball (its weight) but not the floor, nor
// the box, whose STEP key holds from 0 to 0.5 s; the same time again moves nothing.
TEST(GltfAnimation, AReposePlacesOnlyTheInstancesThatMove) {
    const auto file = std::filesystem::path(GLINT_SOURCE_DIR) / "scenes" / "animated.gltf";
    AnimatedGltf animated(file, at(0.2));
    EXPECT_EQ(animated.instances_placed(), 4u);
    animated.pose(0.3);
    EXPECT_EQ(animated.instances_placed(), 2u);
    animated.pose(0.3);
    EXPECT_EQ(animated.instances_placed(), 0u);
    animated.pose(0.6);  // The box hops.
    EXPECT_EQ(animated.instances_placed(), 3u);
}

}  // namespace
}  // namespace glint
