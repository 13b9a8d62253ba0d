#include "frame/frame_region.h"

#include <gtest/gtest.h>

#include "base/error.h"

namespace glint {
namespace {

TEST(RegionArgument, ParsesFourOrderedCorners) {
    EXPECT_EQ(parse_region("0,0,64,36"), (PixelWindow{0, 0, 64, 36}));
    EXPECT_EQ(parse_region("5,7,6,8"), (PixelWindow{5, 7, 6, 8}));
    for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "0,0,0,5", "4,0,3,5", "0,5,5,5", "-1,0,4,4",
                            "0,0,4,4x", "0;0;4;4", "0,,4,4", " 0,0,4,4", "0,0,4,99999999999"})
        EXPECT_FALSE(parse_region(bad)) << "'" << bad << "'";
}

TEST(TileArgument, ParsesIndexBelowCount) {
    const auto t = parse_tile("2/4");
    ASSERT_TRUE(t);
    EXPECT_EQ(t->index, 2);
    EXPECT_EQ(t->count, 4);
    EXPECT_TRUE(parse_tile("0/1"));
    for (const char* bad : {"", "4/4", "5/4", "-1/4", "1/0", "1", "1/2/3", "a/b", "0/65537"})
        EXPECT_FALSE(parse_tile(bad)) << "'" << bad << "'";
}

/// What render_window reads of `glint render`'s arguments.
struct WindowRequest {
    std::optional<PixelWindow> region;
    std::optional<TileChoice> tile;
};

TEST(RenderWindow, WholeFrameRegionOrTile) {
    WindowRequest args;
    EXPECT_EQ(render_window(args.region, args.tile, 64, 36), (PixelWindow{0, 0, 64, 36}));
    args.region = PixelWindow{10, 20, 64, 36};  // Up to the last row and column is inside.
    EXPECT_EQ(render_window(args.region, args.tile, 64, 36), (PixelWindow{10, 20, 64, 36}));
    args.region.reset();
    args.tile = TileChoice{1, 3};
    EXPECT_EQ(render_window(args.region, args.tile, 64, 36), (PixelWindow{21, 0, 42, 36}));
}

TEST(RenderWindow, RegionOutsideTheFrameIsAUsageError) {
    WindowRequest args;
    args.region = PixelWindow{0, 0, 65, 36};
    try {
        render_window(args.region, args.tile, 64, 36);
        FAIL() << "no error";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(),
                     "--region 0,0,65,36 reaches outside the 64x36 frame (x1 <= 64 and y1 <= 36 "
                     "are needed)");
    }
    args.region = PixelWindow{0, 30, 10, 37};
    EXPECT_THROW(render_window(args.region, args.tile, 64, 36), UsageError);
}

TEST(RenderWindow, TooManyTilesIsAUsageError) {
    WindowRequest args;
    args.tile = TileChoice{0, 17};
    EXPECT_THROW(render_window(args.region, args.tile, 4, 4), UsageError);
    args.tile = TileChoice{15, 16};
    EXPECT_EQ(render_window(args.region, args.tile, 4, 4), (PixelWindow{3, 3, 4, 4}));
}

}  // namespace
}  // namespace glint
