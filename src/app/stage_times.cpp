#include "app/stage_times.h"

#include <algorithm>
#include <cstdio>

namespace glint {

void StageTimes::start(std::string name) {
    stop();
    running_ = std::move(name);
    since_ = Clock::now();
}

void StageTimes::stop() {
    if (running_.empty()) return;
    const double seconds = std::chrono::duration<double>(Clock::now() - since_).count();
    // A stage that runs again (each frame of a turntable renders and writes) adds to its total.
    auto same = std::find_if(done_.begin(), done_.end(),
                             [&](const auto& stage) { return stage.first == running_; });
    if (same != done_.end())
        same->second += seconds;
    else
        done_.emplace_back(std::move(running_), seconds);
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
