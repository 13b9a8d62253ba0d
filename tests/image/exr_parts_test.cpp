#include "image/exr_parts.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "image/image_io.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
    return test_scratch_dir("exr_parts");
}

/// A film for window w of a frame whose pixel (x, y) has red x and green y (frame coordinates).
Film region_film(const PixelWindow& w) {
    Film film(w.width(), w.height());
    for (int y = 0; y < w.height(); ++y)
        for (int x = 0; x < w.width(); ++x) {
            film.at(x, y).rgb = {float(w.x0 + x), float(w.y0 + y), 0.25f};
            film.at(x, y).depth = 7.0f;
        }
    return film;
}

fs::path write_part(const std::string& name, const PixelWindow& w) {
    const fs::path path = temp_dir() / name;
    write_image(region_film(w), path, {},
                FrameInfo{w.x0, w.y0, 6, 5, {{"glint:spp", "3"}, {"glint:camera", "main"}}});
    return path;
}

TEST(ExrParts, HeaderHasTheFrameTheRegionAndTheSettings) {
    const PartHeader h = read_part_header(write_part("right.exr", {4, 1, 6, 5}));
    EXPECT_EQ(h.display, (PixelWindow{0, 0, 6, 5}));
    EXPECT_EQ(h.data, (PixelWindow{4, 1, 6, 5}));
    ASSERT_GE(h.channels.size(), 5u);
    EXPECT_EQ(h.channels[0], "R");
    EXPECT_EQ(h.channels[4], "Z");
    // Sorted by name, only glint:* ones.
    const ImageAttributes expected{{"glint:camera", "main"}, {"glint:spp", "3"}};
    EXPECT_EQ(h.settings, expected);
}

TEST(ExrParts, AssembledFramePutsEveryPartInPlace) {
    const std::vector<PartHeader> parts{read_part_header(write_part("b.exr", {0, 2, 6, 5})),
                                        read_part_header(write_part("a.exr", {0, 0, 6, 2}))};
    const ChannelImage frame = assemble_parts(parts);
    ASSERT_EQ(frame.width, 6);
    ASSERT_EQ(frame.height, 5);
    const int r = frame.find("R"), g = frame.find("G"), z = frame.find("Z");
    ASSERT_GE(r, 0);
    EXPECT_EQ(frame.find("nope"), -1);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 6; ++x) {
            EXPECT_EQ(frame.at(std::size_t(y) * 6 + std::size_t(x), r), float(x)) << x << "," << y;
            EXPECT_EQ(frame.at(std::size_t(y) * 6 + std::size_t(x), g), float(y)) << x << "," << y;
            EXPECT_EQ(frame.at(std::size_t(y) * 6 + std::size_t(x), z), 7.0f);
        }

    const fs::path out = temp_dir() / "frame.exr";
    write_frame_exr(frame, parts[0], out);
    const PartHeader merged = read_part_header(out);
    EXPECT_EQ(merged.data, merged.display);
    EXPECT_EQ(merged.channels, parts[0].channels);
    EXPECT_EQ(merged.settings, parts[0].settings);
    const RgbaImage back = read_image(out);
    EXPECT_EQ(back.at(5, 4).r, 5.0f);
    EXPECT_EQ(back.at(5, 4).g, 4.0f);
}

TEST(ExrParts, NonExrAndMissingFilesAreErrorsNamingThem) {
    const fs::path png = temp_dir() / "part.png";
    write_image(region_film({0, 0, 2, 2}), png, {});
    try {
        read_part_header(png);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), png.string() + ": not an EXR file (png)");
    }
    EXPECT_THROW(read_part_header(temp_dir() / "missing.exr"), Error);
    std::ofstream(temp_dir() / "junk.exr") << "not an image";
    EXPECT_THROW(read_part_header(temp_dir() / "junk.exr"), Error);
}

}  // namespace
}  // namespace glint
