#include "app/environment_setup.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "render/equirect.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    return test_scratch_dir("environment") / name;
}

/// Writes a width x height RGB image with OpenImageIO; `pixel(col, row)` gives each texel.
template <class F>
fs::path write_map(const std::string& name, int width, int height, OIIO::TypeDesc format, F pixel) {
    const fs::path path = scratch(name);
    std::vector<float> data;
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            const glm::vec3 c = pixel(col, row);
            data.insert(data.end(), {c.r, c.g, c.b});
        }
    auto out = OIIO::ImageOutput::create(path.string());
    EXPECT_TRUE(out) << path;
    EXPECT_TRUE(out->open(path.string(), OIIO::ImageSpec(width, height, 3, format)));
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, data.data()));
    out->close();
    return path;
}

/// A scene with nothing in it but, optionally, one point light.
Scene scene(bool with_light) {
    Scene s;
    s.source = "empty.gltf";
    if (with_light) s.lights.resize(1);
    return s;
}

TEST(EnvironmentSetup, ReadsAnExrMapWithItsBrightTexelWhereDocumented) {
    // 64 x 32, one texel lit: column 16, row 16, just below the horizon towards -Z.
    const fs::path file =
        write_map("one_texel.exr", 64, 32, OIIO::TypeDesc::FLOAT, [](int c, int r) {
            return glm::vec3(c == 16 && r == 16 ? 100.0f : 0.0f, 0.0f, c == 0 ? 1.0f : 0.0f);
        });
    EnvironmentArgs args;
    args.kind = EnvironmentArgs::Kind::map;
    args.file = file;
    const Environment env = make_environment(args, scene(true), true);
    EXPECT_EQ(env.eval({0.02f, -0.02f, -1}), glm::vec3(100, 0, 0));
    EXPECT_EQ(env.eval({0, 0, 1}), glm::vec3(0.0f));
    EXPECT_EQ(env.eval(equirect_to_direction({0.5f / 64, 0.5f})), glm::vec3(0, 0, 1));
    // Sampling goes where the light is.
    EXPECT_GT(glm::dot(env.sample({0.5f, 0.5f}).wi, glm::vec3(0, 0, -1)), 0.99f);

    args.intensity = 0.5f;
    args.rotate_degrees = 90.0f;  // -Z moves to -X.
    const Environment turned = make_environment(args, scene(true), true);
    EXPECT_EQ(turned.eval({-1, -0.02f, -0.02f}), glm::vec3(50, 0, 0));
}

TEST(EnvironmentSetup, NonTwoToOneMapsAreAccepted) {
    const fs::path file = write_map("square.hdr", 8, 8, OIIO::TypeDesc::FLOAT,
                                    [](int, int r) { return glm::vec3(r < 4 ? 2.0f : 0.0f); });
    const RgbaImage img = read_environment_image(file);
    EXPECT_EQ(img.width, 8);
    EXPECT_EQ(img.height, 8);
    const Environment env = Environment::equirect(img);
    EXPECT_NEAR(env.eval({0, 1, 0}).r, 2.0f, 1e-2f);  // RGBE keeps about 1 % precision.
    EXPECT_EQ(env.eval({0, -1, 0}), glm::vec3(0.0f));
}

TEST(EnvironmentSetup, EightBitMapsAreDecodedFromSrgb) {
    const fs::path file = write_map("grey.png", 4, 2, OIIO::TypeDesc::UINT8,
                                    [](int, int) { return glm::vec3(128.0f / 255.0f); });
    const RgbaImage img = read_environment_image(file);
    EXPECT_NEAR(img.pixels[0].r, 0.2158f, 1e-3f);  // sRGB 128 is linear 0.216.
}

TEST(EnvironmentSetup, UnreadableFilesNameTheFile) {
    auto message = [](const fs::path& file) {
        try {
            read_environment_image(file);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const fs::path missing = scratch("missing.exr");
    fs::remove(missing);
    EXPECT_EQ(message(missing), missing.string() + ": no such file");
    const fs::path garbage = scratch("garbage.exr");
    std::ofstream(garbage) << "not an image";
    EXPECT_EQ(message(garbage).rfind(garbage.string() + ": ", 0), 0u) << message(garbage);
    const fs::path garbage_png = scratch("garbage.png");
    std::ofstream(garbage_png) << "not an image either";
    EXPECT_EQ(message(garbage_png).rfind(garbage_png.string() + ": ", 0), 0u)
        << message(garbage_png);
    const fs::path folder = scratch("a_folder.exr");
    fs::create_directories(folder);
    EXPECT_EQ(message(folder), folder.string() + ": not a regular file");
    for (const std::string& m : {message(garbage), message(garbage_png)})
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(EnvironmentSetup, SceneDefaultIsWhiteOnlyWithoutLights) {
    EnvironmentArgs args;
    EXPECT_TRUE(make_environment(args, scene(true), true).is_black());
    EXPECT_EQ(make_environment(args, scene(false), true).eval({0, 1, 0}), glm::vec3(1.0f));
    args.intensity = 2.5f;  // Scales the default too.
    EXPECT_EQ(make_environment(args, scene(false), true).eval({0, 1, 0}), glm::vec3(2.5f));
    // An emissive material lights the scene only when brighter than 1: a glowing texture at
    // strength 1 is too weak to be the only light.
    Scene emissive = scene(false);
    emissive.materials.resize(1);
    emissive.materials[0].emissive_factor = glm::vec3(1.0f);
    EXPECT_FALSE(make_environment(args, emissive, true).is_black());
    emissive.materials[0].emissive_strength = 4.0f;
    EXPECT_TRUE(make_environment(args, emissive, true).is_black());
}

TEST(EnvironmentSetup, ExplicitKindsIgnoreTheScenesLights) {
    EnvironmentArgs args;
    args.kind = EnvironmentArgs::Kind::none;
    EXPECT_TRUE(make_environment(args, scene(false), true).is_black());
    args.kind = EnvironmentArgs::Kind::constant;
    args.radiance = {0.1f, 0.2f, 0.4f};
    args.intensity = 2.0f;
    EXPECT_EQ(make_environment(args, scene(true), true).eval({1, 0, 0}),
              glm::vec3(0.2f, 0.4f, 0.8f));
    args.kind = EnvironmentArgs::Kind::sky;
    args.intensity = 1.0f;
    const Environment sky = make_environment(args, scene(true), true);
    EXPECT_FALSE(sky.is_black());
    EXPECT_GT(sky.eval({0, 1, 0}).b, sky.eval({0, -1, 0}).b);  // Blue above, ground below.
    args.sun_elevation_degrees = 90.0f;
    EXPECT_GT(make_environment(args, scene(true), true).eval({0, 1, 0}).r, 1000.0f);
}

}  // namespace
}  // namespace glint
