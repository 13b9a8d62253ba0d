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

}  // namespace
}  // namespace glint
