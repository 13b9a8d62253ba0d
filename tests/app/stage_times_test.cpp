#include "app/stage_times.h"

#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <thread>

namespace glint {
namespace {

TEST(StageTimes, RecordsEachStageInOrderWithItsDuration) {
    const auto before = std::chrono::steady_clock::now();
    StageTimes stages;
    stages.start("load");
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    stages.start("bvh");  // Ends "load".
    stages.start("render");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    stages.stop();
    stages.stop();  // Nothing running: no stage added.
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();

    const auto& s = stages.stages();
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].first, "load");
    EXPECT_EQ(s[1].first, "bvh");
    EXPECT_EQ(s[2].first, "render");
    EXPECT_GE(s[0].second, 0.030);
    EXPECT_LT(s[1].second, s[0].second);
    EXPECT_GE(s[2].second, 0.010);
    EXPECT_LE(s[0].second + s[1].second + s[2].second, wall);
}

TEST(StageTimes, SummaryNamesEveryStageToTheMillisecond) {
    StageTimes stages;
    EXPECT_EQ(stages.summary(), "stages:");
    stages.start("load");
    stages.start("write");
    stages.stop();
    EXPECT_TRUE(std::regex_match(stages.summary(),
                                 std::regex(R"(stages: load \d+\.\d{3} s, write \d+\.\d{3} s)")))
        << stages.summary();
}

}  // namespace
}  // namespace glint
