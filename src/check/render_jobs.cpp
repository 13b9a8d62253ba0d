#include "check/render_jobs.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>

extern char** environ;

namespace glint {
namespace {

/// The last non-empty line of a file (a render's error message), at most 300 characters.
std::string last_line(const std::filesystem::path& log) {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last.substr(0, 300);
}

/// Starts the job; returns its pid, or -1 with `error` set.
pid_t spawn(const std::filesystem::path& program, const RenderJob& job, int& error) {
    std::vector<std::string> args = job.args;
    args.insert(args.begin(), program.string());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    error = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return error == 0 ? pid : -1;
}

}  // namespace

void run_jobs(const std::filesystem::path& program, const std::vector<RenderJob>& jobs,
              int parallel, const std::function<void(std::size_t, const RenderOutcome&)>& done) {
    using Clock = std::chrono::steady_clock;
    struct Running {
        std::size_t index;
        Clock::time_point start;
    };
    std::map<pid_t, Running> running;
    std::size_t next = 0;
    while (next < jobs.size() || !running.empty()) {
        while (next < jobs.size() && int(running.size()) < std::max(parallel, 1)) {
            int error = 0;
            const pid_t pid = spawn(program, jobs[next], error);
            if (pid < 0)
                done(next,
                     {127, "cannot run " + program.string() + ": " + std::strerror(error), 0.0});
            else
                running[pid] = {next, Clock::now()};
            ++next;
        }
        if (running.empty()) continue;
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) {
            if (errno == EINTR) continue;
            break;  // No children left to wait for: cannot happen while `running` is not empty.
        }
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        const std::size_t index = it->second.index;
        RenderOutcome outcome;
        outcome.seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
        running.erase(it);
        outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        outcome.message = last_line(jobs[index].log);
        if (WIFSIGNALED(status) && outcome.message.empty())
            outcome.message = std::string("killed by signal ") + strsignal(WTERMSIG(status));
        done(index, outcome);
    }
}

}  // namespace glint
