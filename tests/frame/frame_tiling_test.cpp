#include "frame/frame_tiling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace glint {
namespace {

std::vector<PixelWindow> all_tiles(int width, int height, int count) {
    const std::optional<TileGrid> grid = tile_grid(width, height, count);
    EXPECT_TRUE(grid) << width << "x" << height << " / " << count;
    std::vector<PixelWindow> tiles;
    if (grid)
        for (int i = 0; i < count; ++i) tiles.push_back(tile_window(width, height, *grid, i));
    return tiles;
}

TEST(TileLayout, CoversEveryPixelExactlyOnce) {
    for (const auto& [w, h] : {std::pair{64, 36}, {1280, 720}, {7, 5}, {1, 9}, {100, 1}})
        for (int n : {1, 2, 3, 4, 5, 6, 7, 12, 16, 35}) {
            if (!tile_grid(w, h, n)) continue;  // e.g. 7 tiles of a 1x9 frame.
            const std::vector<PixelWindow> tiles = all_tiles(w, h, n);
            std::vector<int> hits(std::size_t(w) * h, 0);
            for (const PixelWindow& t : tiles) {
                ASSERT_FALSE(t.empty());
                ASSERT_TRUE((PixelWindow{0, 0, w, h}.contains(t))) << to_string(t);
                for (int y = t.y0; y < t.y1; ++y)
                    for (int x = t.x0; x < t.x1; ++x) ++hits[std::size_t(y) * w + x];
            }
            EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int c) { return c == 1; }))
                << w << "x" << h << " in " << n << " tiles";
        }
}

TEST(TileLayout, BalancedToOneRowAndColumn) {
    for (const auto& [w, h] : {std::pair{64, 36}, {1280, 720}, {1919, 1079}, {13, 11}})
        for (int n : {2, 3, 4, 6, 7, 9, 10, 24}) {
            const std::vector<PixelWindow> tiles = all_tiles(w, h, n);
            int min_w = w, max_w = 0, min_h = h, max_h = 0;
            for (const PixelWindow& t : tiles) {
                min_w = std::min(min_w, t.width()), max_w = std::max(max_w, t.width());
                min_h = std::min(min_h, t.height()), max_h = std::max(max_h, t.height());
            }
            EXPECT_LE(max_w - min_w, 1) << w << "x" << h << " / " << n;
            EXPECT_LE(max_h - min_h, 1) << w << "x" << h << " / " << n;
        }
}

TEST(TileLayout, NearSquareGridNumberedRowByRow) {
    // 1280x720 in 4: 2x2 cells of 640x360 beat 4x1 (320x720) and 1x4 (1280x180).
    const std::optional<TileGrid> four = tile_grid(1280, 720, 4);
    ASSERT_TRUE(four);
    EXPECT_EQ(four->columns, 2);
    EXPECT_EQ(four->rows, 2);
    EXPECT_EQ(tile_window(1280, 720, *four, 1), (PixelWindow{640, 0, 1280, 360}));
    EXPECT_EQ(tile_window(1280, 720, *four, 2), (PixelWindow{0, 360, 640, 720}));
    // A prime count is a row of columns on a wide frame, a stack of bands on a tall one.
    EXPECT_EQ(tile_grid(1280, 720, 3)->columns, 3);
    EXPECT_EQ(tile_grid(720, 1280, 3)->rows, 3);
    EXPECT_EQ(tile_window(64, 36, *tile_grid(64, 36, 3), 2), (PixelWindow{42, 0, 64, 36}));
}

TEST(TileLayout, RefusesCountsThatDoNotFit) {
    EXPECT_FALSE(tile_grid(4, 4, 17));
    EXPECT_FALSE(tile_grid(4, 4, 5));  // Prime and above both sides.
    EXPECT_TRUE(tile_grid(4, 4, 16));  // One pixel each.
    EXPECT_FALSE(tile_grid(1, 1, 2));
}

class TilingProblem : public ::testing::Test {
  protected:
    std::optional<std::string> problem(const std::vector<PixelWindow>& parts) const {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < parts.size(); ++i) names.push_back('p' + std::to_string(i));
        return tiling_problem(frame_, parts, names);
    }
    PixelWindow frame_{0, 0, 10, 6};
};

TEST_F(TilingProblem, ExactTilingsPass) {
    EXPECT_FALSE(problem({{0, 0, 10, 6}}));
    EXPECT_FALSE(problem({{5, 0, 10, 6}, {0, 3, 5, 6}, {0, 0, 5, 3}}));  // Any order.
}

TEST_F(TilingProblem, NamesTheFirstGap) {
    EXPECT_EQ(problem({{0, 0, 10, 2}, {0, 4, 10, 6}, {0, 2, 3, 4}, {7, 2, 10, 4}}),
              "gap: no part covers pixels x=3..6, y=2");
    EXPECT_EQ(problem({{0, 0, 10, 5}}), "gap: no part covers pixels x=0..9, y=5");
    EXPECT_EQ(problem({{1, 0, 10, 6}}), "gap: no part covers pixels x=0, y=0");
    EXPECT_EQ(problem({{0, 0, 4, 6}, {5, 0, 10, 6}}), "gap: no part covers pixels x=4, y=0");
}

TEST_F(TilingProblem, NamesOverlappingPartsAndPixels) {
    EXPECT_EQ(problem({{0, 0, 6, 6}, {4, 0, 10, 6}}), "p0 and p1 overlap in pixels 4,0,6,6");
    // Same pixel count as the frame, so only the overlap test can catch it.
    EXPECT_EQ(problem({{0, 0, 10, 3}, {0, 2, 10, 5}}), "p0 and p1 overlap in pixels 0,2,10,3");
}

TEST_F(TilingProblem, NamesAPartOutsideTheFrame) {
    EXPECT_EQ(problem({{0, 0, 10, 6}, {8, 4, 12, 7}}),
              "p1: data window 8,4,12,7 lies outside the 10x6 frame");
}

}  // namespace
}  // namespace glint
