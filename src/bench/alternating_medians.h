#pragma once

#include <functional>
#include <vector>

namespace glint {

/// Times each of `runs` `repeat` times, after one untimed warm-up each, taking turns (run 0,
/// run 1, run 0, ...) so that a change of machine load mid-measurement weighs on every kernel
/// alike and their ratio stays fair. Returns each run's median, in seconds.
std::vector<double> alternating_medians(int repeat, const std::vector<std::function<void()>>& runs);

}  // namespace glint
