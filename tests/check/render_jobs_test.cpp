// Child processes of glint check: exit codes, signals, messages and the parallelism limit.

#include "check/render_jobs.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path work_dir() {
    const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test_output" / "check_jobs" /
                         testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(RenderJobs, ReportsExitCodesSignalsAndTheLastLine) {
    const fs::path dir = work_dir();
    const std::vector<RenderJob> jobs = {
        {{"-c", "echo progress; echo 'glint: error: broken' >&2; exit 3"}, dir / "a.log"},
        {{"-c", "kill -SEGV $$"}, dir / "b.log"},
        {{"-c", "exit 0"}, dir / "c.log"},
    };
    std::vector<RenderOutcome> out(jobs.size());
    std::set<std::size_t> seen;
    run_jobs("/bin/sh", jobs, 1, [&](std::size_t i, const RenderOutcome& o) {
        EXPECT_TRUE(seen.insert(i).second) << "job " << i << " reported twice";
        out[i] = o;
    });
    EXPECT_EQ(seen.size(), 3u);
    EXPECT_EQ(out[0].exit_code, 3);
    EXPECT_EQ(out[0].message, "glint: error: broken");  // stderr goes to the log too.
    EXPECT_EQ(out[1].exit_code, 128 + 11);              // A crash is an outcome, not our death.
    EXPECT_EQ(out[1].message, "killed by signal Segmentation fault");
    EXPECT_EQ(out[2].exit_code, 0);
    EXPECT_GE(out[0].seconds, 0.0);
}

TEST(RenderJobs, RunsAtMostTheGivenNumberAtOnce) {
    const fs::path dir = work_dir();
    // Each job records how many job markers exist while it runs, then removes its own.
    std::vector<RenderJob> jobs;
    for (int i = 0; i < 6; ++i) {
        const std::string marker = (dir / ("running" + std::to_string(i))).string();
        jobs.push_back({{"-c", "touch " + marker + "; sleep 0.2; ls " + dir.string() +
                                   " | grep -c running; rm " + marker},
                        dir / ("job" + std::to_string(i) + ".log")});
    }
    int most = 0;
    run_jobs("/bin/sh", jobs, 2, [&](std::size_t, const RenderOutcome& o) {
        EXPECT_EQ(o.exit_code, 0);
        most = std::max(most, std::stoi(o.message));
    });
    EXPECT_EQ(most, 2);
}

TEST(RenderJobs, AProgramThatCannotStartIsReported) {
    const fs::path dir = work_dir();
    int code = 0;
    std::string message;
    run_jobs(dir / "no_such_program", {{{}, dir / "x.log"}}, 1,
             [&](std::size_t, const RenderOutcome& o) {
                 code = o.exit_code;
                 message = o.message;
             });
    EXPECT_EQ(code, 127);
    EXPECT_NE(message.find("no_such_program"), std::string::npos) << message;
}

}  // namespace
}  // namespace glint
