#pragma once

#include <atomic>
#include <stop_token>
#include <thread>

namespace glint {

/// Turns SIGINT and SIGTERM into a stop request that the renderer polls between tiles. Instead of
/// a signal handler writing a global flag, the signals are blocked in every thread (create the
/// watcher before any other thread, so they inherit the mask) and one thread waits for them
/// synchronously. Restores the previous mask when destroyed.
class InterruptWatcher {
  public:
    InterruptWatcher();
    ~InterruptWatcher();
    InterruptWatcher(const InterruptWatcher&) = delete;
    InterruptWatcher& operator=(const InterruptWatcher&) = delete;

    std::stop_token token() const { return source_.get_token(); }
    /// The signal that arrived, or 0.
    int signal() const { return signal_.load(); }

  private:
    std::stop_source source_;
    std::atomic<int> signal_{0};
    std::jthread waiter_;
};

}  // namespace glint
