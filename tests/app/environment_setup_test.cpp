#include "app/environment_setup.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "render/equirect.h"
#include "render/studio.h"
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

TEST(EnvironmentSetup, ReadsAnExrMapWithItsBrightTexelWhereDocumented) {
    // 64 x 32, one texel lit: column 16, row 16, just below the horizon towards -Z.
    const fs::path file =
        write_map("one_texel.exr", 64, 32, OIIO::TypeDesc::FLOAT, [](int c, int r) {
            return glm::vec3(c == 16 && r == 16 ? 100.0f : 0.0f, 0.0f, c == 0 ? 1.0f : 0.0f);
        });
    EnvironmentArgs args;
    args.kind = EnvironmentArgs::Kind::map;
    args.file = file;
    const Environment env = make_environment(args, 0.0f);
    EXPECT_EQ(env.eval({0.02f, -0.02f, -1}), glm::vec3(100, 0, 0));
    EXPECT_EQ(env.eval({0, 0, 1}), glm::vec3(0.0f));
    EXPECT_EQ(env.eval(equirect_to_direction({0.5f / 64, 0.5f})), glm::vec3(0, 0, 1));
    // Sampling goes where the light is.
    EXPECT_GT(glm::dot(env.sample({0.5f, 0.5f}).wi, glm::vec3(0, 0, -1)), 0.99f);

    args.intensity = 0.5f;
    args.rotate_degrees = 90.0f;  // -Z moves to -X.
    const Environment turned = make_environment(args, 0.0f);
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

TEST(EnvironmentSetup, SceneDefaultIsTheStudioTurnedWithTheCamera) {
    EnvironmentArgs args;
    const StudioModel studio;
    const Environment front = make_environment(args, 0.0f);
    ASSERT_FALSE(front.is_black());
    // Towards the key light's centre the map holds the studio's radiance there (nearest texel).
    const glm::vec3 key = glm::normalize(studio.key.direction);
    EXPECT_NEAR(front.eval(key).r, studio_radiance(studio, key), 0.05f);
    // A camera at +X (yaw 90) sees the same layout: what was at +Z is now at +X.
    const Environment side = make_environment(args, 90.0f);
    const glm::vec3 turned(key.z, key.y, -key.x);  // key turned 90 degrees about +Y.
    EXPECT_NEAR(side.eval(turned).r, front.eval(key).r, 1e-4f);
    args.intensity = 2.5f;  // Scales the default too; --env-rotate adds to the camera's turn.
    args.rotate_degrees = 30.0f;
    EXPECT_NEAR(make_environment(args, 60.0f).eval(turned).r, 2.5f * front.eval(key).r, 1e-3f);
}

TEST(EnvironmentSetup, CameraYawIsTheViewersHeading) {
    CameraSpec cam;  // At the origin looking down -Z: the viewer is on +Z.
    EXPECT_FLOAT_EQ(camera_yaw_degrees(cam), 0.0f);
    cam.to_world = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0));
    EXPECT_NEAR(camera_yaw_degrees(cam), 90.0f, 1e-4f);  // Looking down -X from +X.
    // Straight down, image top towards -Z: the viewer stands on +Z.
    cam.to_world = glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(1, 0, 0));
    EXPECT_NEAR(camera_yaw_degrees(cam), 0.0f, 1e-4f);
}

TEST(EnvironmentSetup, ExplicitKindsDoNotTurnWithTheCamera) {
    EnvironmentArgs args;
    args.kind = EnvironmentArgs::Kind::none;
    EXPECT_TRUE(make_environment(args, 0.0f).is_black());
    args.kind = EnvironmentArgs::Kind::constant;
    args.radiance = {0.1f, 0.2f, 0.4f};
    args.intensity = 2.0f;
    EXPECT_EQ(make_environment(args, 0.0f).eval({1, 0, 0}), glm::vec3(0.2f, 0.4f, 0.8f));
    args.kind = EnvironmentArgs::Kind::sky;
    args.intensity = 1.0f;
    const Environment sky = make_environment(args, 0.0f);
    EXPECT_FALSE(sky.is_black());
    EXPECT_GT(sky.eval({0, 1, 0}).b, sky.eval({0, -1, 0}).b);  // Blue above, ground below.
    const glm::vec3 d = glm::normalize(glm::vec3(1, 0.2f, 0.5f));
    EXPECT_EQ(make_environment(args, 90.0f).eval(d), sky.eval(d));  // The camera does not turn it.
    args.sun_elevation_degrees = 90.0f;
    EXPECT_GT(make_environment(args, 0.0f).eval({0, 1, 0}).r, 1000.0f);
}

}  // namespace
}  // namespace glint
