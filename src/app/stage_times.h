#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace glint {

/// The wall-clock time of a command's stages, in the order they ran, for `render --timings`:
/// where a slow render spends its time (parsing and textures, the BVH, tracing, the encoder)
/// without a profiler.
class StageTimes {
  public:
    /// Ends the running stage, if any, and starts `name`.
    void start(std::string name);
    /// Ends the running stage.
    void stop();
    /// The finished stages and their seconds; a stage started again adds to its first entry.
    const std::vector<std::pair<std::string, double>>& stages() const { return done_; }
    /// "stages: load 0.412 s, bvh 0.523 s, ...", to the millisecond.
    std::string summary() const;

  private:
    using Clock = std::chrono::steady_clock;
    std::vector<std::pair<std::string, double>> done_;
    std::string running_;
    Clock::time_point since_;
};

}  // namespace glint
