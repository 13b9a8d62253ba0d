#include "render/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace glint {
namespace {

TEST(Parallel, EveryPixelIsCoveredExactlyOnce) {
    for (int threads : {1, 2, 7}) {
        const int w = 101, h = 37;
        std::vector<std::atomic<int>> hits(w * h);
        parallel_for_tiles(w, h, 16, threads, [&](const Tile& t) {
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x) ++hits[y * w + x];
        });
        for (auto& c : hits) ASSERT_EQ(c.load(), 1) << threads << " threads";
    }
}

TEST(Parallel, WorkerExceptionIsRethrownOnTheCaller) {
    EXPECT_THROW(parallel_for_tiles(64, 64, 8, 2,
                                    [](const Tile& t) {
                                        if (t.x0 == 32 && t.y0 == 32)
                                            throw std::runtime_error("boom");
                                    }),
                 std::runtime_error);
}

}  // namespace
}  // namespace glint
