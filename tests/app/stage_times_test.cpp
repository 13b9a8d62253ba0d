#include "app/stage_times.h"

#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <string>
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

/// Whether `s` is `pattern` with every '#' standing for one or more digits and every '9' for
/// exactly one (std::regex is avoided: GCC 12 warns inside its headers).
bool matches(const std::string& s, const std::string& pattern) {
    std::size_t i = 0;
    for (char p : pattern) {
        const auto digit = [&] { return i < s.size() && std::isdigit((unsigned char)s[i]); };
        if (p == '#') {
            if (!digit()) return false;
            while (digit()) ++i;
        } else if (p == '9') {
            if (!digit()) return false;
            ++i;
        } else if (i >= s.size() || s[i++] != p) {
            return false;
        }
    }
    return i == s.size();
}

TEST(StageTimes, SummaryNamesEveryStageToTheMillisecond) {
    EXPECT_TRUE(matches("stages: load 12.345 s", "stages: load #.999 s"));  // The helper itself.
    EXPECT_FALSE(matches("stages: load 1.23 s", "stages: load #.999 s"));
    StageTimes stages;
    EXPECT_EQ(stages.summary(), "stages:");
    stages.start("load");
    stages.start("write");
    stages.stop();
    EXPECT_TRUE(matches(stages.summary(), "stages: load #.999 s, write #.999 s"))
        << stages.summary();
}

}  // namespace
}  // namespace glint
