#include "base/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace glint {

int hardware_threads() {
    return std::max(1u, std::thread::hardware_concurrency());
}

void parallel_for_index(int count, int threads, const std::function<void(int)>& task,
                        std::stop_token stop) {
    if (threads <= 1) {
        for (int i = 0; i < count && !stop.stop_requested(); ++i) task(i);
        return;
    }
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto worker = [&] {
        for (int i; !failed.load(std::memory_order_relaxed) && !stop.stop_requested() &&
                    (i = next.fetch_add(1)) < count;) {
            try {
                task(i);
            } catch (...) {
                std::lock_guard lock(error_mutex);
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    };
    {
        std::vector<std::jthread> pool;
        for (int t = 0; t < std::min(threads, count); ++t) pool.emplace_back(worker);
    }  // jthreads join here.
    if (error) std::rethrow_exception(error);
}

void parallel_for_chunks(std::size_t count, std::size_t chunk, int threads,
                         const std::function<void(std::size_t, std::size_t)>& body) {
    const int chunks = int((count + chunk - 1) / chunk);
    parallel_for_index(chunks, threads, [&](int i) {
        const std::size_t begin = std::size_t(i) * chunk;
        body(begin, std::min(begin + chunk, count));
    });
}

}  // namespace glint
