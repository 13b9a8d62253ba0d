#include "render/parallel.h"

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

namespace {

/// Calls task(i) for i in [0, count) on `threads` workers taking indices from one counter;
/// the first exception stops the handing out and is rethrown after the join.
void run_indexed(int count, int threads, std::stop_token stop,
                 const std::function<void(int)>& task) {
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

}  // namespace

void parallel_for_tiles(int width, int height, int tile_size, int threads,
                        const std::function<void(const Tile&)>& body, std::stop_token stop) {
    const int tiles_x = (width + tile_size - 1) / tile_size;
    const int tiles_y = (height + tile_size - 1) / tile_size;
    run_indexed(tiles_x * tiles_y, threads, stop, [&](int i) {
        const int x0 = (i % tiles_x) * tile_size, y0 = (i / tiles_x) * tile_size;
        body(Tile{x0, y0, std::min(x0 + tile_size, width), std::min(y0 + tile_size, height)});
    });
}

void parallel_for_chunks(std::size_t count, std::size_t chunk, int threads,
                         const std::function<void(std::size_t, std::size_t)>& body) {
    const int chunks = int((count + chunk - 1) / chunk);
    run_indexed(chunks, threads, {}, [&](int i) {
        const std::size_t begin = std::size_t(i) * chunk;
        body(begin, std::min(begin + chunk, count));
    });
}

}  // namespace glint
