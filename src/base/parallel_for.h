#pragma once

#include <cstddef>
#include <functional>
#include <stop_token>

namespace glint {

/// Calls task(i) for every i in [0, count) on `threads` worker threads (threads <= 1 runs
/// inline, for debugging). Indices are handed out in increasing order from a shared counter;
/// each is processed by one thread. The first exception a task throws is rethrown here after
/// all workers have stopped; the remaining indices are skipped. A stop request skips the
/// remaining indices too; tasks already started finish.
void parallel_for_index(int count, int threads, const std::function<void(int)>& task,
                        std::stop_token stop = {});

/// Runs body(begin, end) over [0, count) in chunks of `chunk` items on `threads` threads, with the
/// same scheduling and exception rules as parallel_for_index.
void parallel_for_chunks(std::size_t count, std::size_t chunk, int threads,
                         const std::function<void(std::size_t, std::size_t)>& body);

/// The number of hardware threads (at least 1).
int hardware_threads();

}  // namespace glint
