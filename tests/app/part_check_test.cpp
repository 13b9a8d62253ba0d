#include "app/part_check.h"

#include <gtest/gtest.h>

#include <fstream>

#include "app/render_settings.h"
#include "base/error.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

PartHeader part(const std::string& name, PixelWindow data, const std::string& spp = "4") {
    PartHeader h;
    h.path = name;
    h.display = {0, 0, 8, 4};
    h.data = data;
    h.channels = {"R", "G", "B", "A"};
    h.settings = {{"glint:exposure", "0.5"},
                  {"glint:spp", spp},
                  {"glint:tonemap", "none"},
                  {"glint:version", "glint 0.1.0"}};
    return h;
}

std::string error_of(const std::vector<PartHeader>& parts) {
    try {
        check_parts(parts);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(PartCheck, MatchingPartsThatTileTheFramePass) {
    EXPECT_EQ(error_of({part("a", {0, 0, 4, 4}), part("b", {4, 0, 8, 4})}), "");
}

TEST(PartCheck, NamesThePartWithOtherSettings) {
    EXPECT_EQ(error_of({part("a", {0, 0, 4, 4}), part("b", {4, 0, 8, 4}, "8")}),
              "b: glint:spp is '8' but a has '4'; parts must be rendered with the same settings");
    PartHeader missing = part("b", {4, 0, 8, 4});
    missing.settings.erase(missing.settings.begin());
    EXPECT_EQ(error_of({part("a", {0, 0, 4, 4}), missing}),
              "b: glint:exposure is missing but a has '0.5'; parts must be rendered with the same "
              "settings");
}

TEST(PartCheck, NamesThePartWithOtherDisplayWindowOrChannels) {
    PartHeader wide = part("b", {4, 0, 8, 4});
    wide.display = {0, 0, 9, 4};
    EXPECT_EQ(error_of({part("a", {0, 0, 4, 4}), wide}),
              "b: display window 0,0,9,4 differs from a's 0,0,8,4");
    PartHeader rgb = part("b", {4, 0, 8, 4});
    rgb.channels.pop_back();
    EXPECT_EQ(error_of({part("a", {0, 0, 4, 4}), rgb}),
              "b: channels R,G,B differ from a's R,G,B,A");
}

TEST(PartCheck, GapsAndOverlapsAreRefused) {
    EXPECT_EQ(error_of({part("a", {0, 0, 4, 4}), part("b", {5, 0, 8, 4})}),
              "parts do not tile the frame 0,0,8,4: gap: no part covers pixels x=4, y=0");
    EXPECT_EQ(error_of({part("a", {0, 0, 5, 4}), part("b", {4, 0, 8, 4})}),
              "parts do not tile the frame 0,0,8,4: a and b overlap in pixels 4,0,5,4");
}

TEST(PartCheck, InterruptedPartsAreRefused) {
    PartHeader partial = part("b", {4, 0, 8, 4});
    partial.settings.emplace_back("glint:partial", "interrupted");
    EXPECT_EQ(error_of({part("a", {0, 0, 4, 4}), partial}),
              "b: an interrupted render (--save-partial), with pixels missing");
}

TEST(PartCheck, PartsWithoutGlintSettingsAreRefused) {
    PartHeader foreign = part("x.exr", {0, 0, 8, 4});
    foreign.settings.clear();
    EXPECT_NE(error_of({foreign}).find("x.exr: no glint:* settings"), std::string::npos);
}

TEST(PartCheck, RecordedDisplaySettings) {
    const DisplaySettings d = recorded_display(part("a", {0, 0, 8, 4}));
    EXPECT_EQ(d.exposure_ev, 0.5f);
    EXPECT_EQ(d.tonemap, Tonemap::none);
    PartHeader bad = part("a", {0, 0, 8, 4});
    bad.settings[0].second = "half";
    EXPECT_THROW(recorded_display(bad), Error);
}

TEST(RenderSettings, SceneIdentityIsNameAndContentNotFolder) {
    const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test_output" / "render_settings";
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
    EXPECT_EQ(value("glint:env"), "default");
    b.seed = 2;
    EXPECT_NE(render_settings(b, 64, 36), s);
    EXPECT_NE(render_settings(a, 64, 37), s);
}

}  // namespace
}  // namespace glint
