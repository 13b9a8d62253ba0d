#include "frame/part_check.h"

#include <gtest/gtest.h>

#include "base/error.h"

namespace glint {
namespace {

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

}  // namespace
}  // namespace glint
