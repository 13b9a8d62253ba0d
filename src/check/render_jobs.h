#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace glint {

/// One child process: its arguments (without the program) and the file that gets its output.
struct RenderJob {
    std::vector<std::string> args;
    std::filesystem::path log;
};

/// How a child ended: its exit code (128 + N when killed by signal N) and the last line it
/// printed, which for glint is the error message.
struct RenderOutcome {
    int exit_code = 0;
    std::string message;
    double seconds = 0.0;  ///< Wall time from start to exit.
};

/// Runs `program` once per job with stdin from /dev/null and stdout + stderr into the job's log,
/// at most `parallel` at a time, and calls `done(index, outcome)` as each finishes (on the
/// calling thread). Separate processes mean a crashing render cannot take the caller down.
void run_jobs(const std::filesystem::path& program, const std::vector<RenderJob>& jobs,
              int parallel, const std::function<void(std::size_t, const RenderOutcome&)>& done);

}  // namespace glint
