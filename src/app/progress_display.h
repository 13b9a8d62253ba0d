#pragma once

#include <chrono>
#include <mutex>

namespace glint {

/// Percent, elapsed time and ETA on one stderr line, redrawn at most ten times a second.
/// Disabled, it prints nothing (not a terminal, or --quiet). Safe to update from any thread.
class ProgressDisplay {
  public:
    explicit ProgressDisplay(bool enabled);
    void update(double fraction);
    /// Clears the line.
    void finish();

  private:
    bool enabled_;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace glint
