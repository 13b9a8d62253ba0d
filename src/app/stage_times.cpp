#include "app/stage_times.h"

#include <cstdio>

namespace glint {

void StageTimes::start(std::string name) {
    stop();
    running_ = std::move(name);
    since_ = Clock::now();
}

void StageTimes::stop() {
    if (running_.empty()) return;
    done_.emplace_back(std::move(running_),
                       std::chrono::duration<double>(Clock::now() - since_).count());
    running_.clear();
}

std::string StageTimes::summary() const {
    std::string line = "stages:";
    for (std::size_t i = 0; i < done_.size(); ++i) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, " %.3f s", done_[i].second);
        line += (i ? ", " : " ") + done_[i].first + seconds;
    }
    return line;
}

}  // namespace glint
