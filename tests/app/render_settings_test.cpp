#include "app/render_settings.h"

#include <gtest/gtest.h>

#include <fstream>

#include "base/error.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

TEST(RenderSettings, SceneIdentityIsNameAndContentNotFolder) {
    const fs::path dir = test_scratch_dir("render_settings");
    fs::create_directories(dir / "other");
    auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
    write(dir / "s.gltf", "abc");
    write(dir / "other" / "s.gltf", "abc");
    const std::string id = file_identity(dir / "s.gltf");
    // FNV-1a 64 of "abc", the published test vector.
    EXPECT_EQ(id, "s.gltf, 3 bytes, fnv1a64 e71fa2190541574b");
    EXPECT_EQ(file_identity(dir / "other" / "s.gltf"), id);
    write(dir / "other" / "s.gltf", "abd");
    EXPECT_NE(file_identity(dir / "other" / "s.gltf"), id);
    EXPECT_THROW(file_identity(dir / "missing.gltf"), Error);
}

TEST(RenderSettings, RecordsWhatChangesPixelsButNotThreads) {
    const fs::path scene = fs::path(GLINT_SOURCE_DIR) / "scenes" / "default.gltf";
    RenderArgs a;
    a.scene = scene;
    a.spp = 5;
    a.exposure = -1.5f;
    RenderArgs b = a;
    b.threads = 7;
    b.quiet = true;
    b.region = PixelWindow{0, 0, 1, 1};
    EXPECT_EQ(render_settings(a, 64, 36), render_settings(b, 64, 36));
    const ImageAttributes s = render_settings(a, 64, 36);
    auto value = [&](const std::string& key) {
        for (const auto& [k, v] : s)
            if (k == key) return v;
        return std::string("(none)");
    };
    EXPECT_EQ(value("glint:spp"), "5");
    EXPECT_EQ(value("glint:resolution"), "64x36");
    EXPECT_EQ(value("glint:exposure"), "-1.5");
    EXPECT_EQ(value("glint:env"), "default, intensity 1, rotate 0");
    b.environment.intensity = 2.0f;  // Every environment flag changes the pixels.
    EXPECT_NE(render_settings(b, 64, 36), s);
    b.environment.intensity = 1.0f;
    b.environment.kind = EnvironmentArgs::Kind::sky;
    EXPECT_NE(render_settings(b, 64, 36), s);
    b.environment = a.environment;
    for (auto change :
         {+[](RenderArgs& r) { r.clamp = 4.0f; }, +[](RenderArgs& r) { r.transparent = true; },
          +[](RenderArgs& r) { r.filter = "mitchell"; },
          +[](RenderArgs& r) { r.filter_radius = 1.0f; },
          +[](RenderArgs& r) { r.noise = 0.01f; }}) {
        RenderArgs c = a;
        change(c);
        EXPECT_NE(render_settings(c, 64, 36), s);  // Film flags change pixels too.
    }
    b.seed = 2;
    EXPECT_NE(render_settings(b, 64, 36), s);
    EXPECT_NE(render_settings(a, 64, 37), s);
}

TEST(RenderSettings, CameraAttributesGiveTheViewExactly) {
    CameraSpec view;
    view.yfov = 0.1f;  // Not a short decimal in binary: it must still round-trip.
    view.to_world[3] = glm::vec4(1.5f, -2.0f, 1e-8f, 1.0f);
    const ImageAttributes a = camera_attributes(view);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].first, "glint:camera_to_world");
    EXPECT_EQ(a[0].second, "1 0 0 0 0 1 0 0 0 0 1 0 1.5 -2 9.99999994e-09 1");
    EXPECT_EQ(a[1], (std::pair<std::string, std::string>{"glint:camera_projection",
                                                         "perspective yfov 0.100000001"}));
    EXPECT_EQ(std::stof(a[1].second.substr(17)), 0.1f);
    view.projection = Projection::orthographic;
    view.xmag = 2.0f;
    view.ymag = 0.75f;
    EXPECT_EQ(camera_attributes(view)[1].second, "orthographic xmag 2 ymag 0.75");
}

}  // namespace
}  // namespace glint
