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

void parallel_for_tiles(int width, int height, int tile_size, int threads,
                        const std::function<void(const Tile&)>& body, std::stop_token stop) {
    const int tiles_x = (width + tile_size - 1) / tile_size;
    const int tiles_y = (height + tile_size - 1) / tile_size;
    const int count = tiles_x * tiles_y;
    auto tile_at = [&](int i) {
        const int x0 = (i % tiles_x) * tile_size, y0 = (i / tiles_x) * tile_size;
        return Tile{x0, y0, std::min(x0 + tile_size, width), std::min(y0 + tile_size, height)};
    };
    if (threads <= 1) {
        for (int i = 0; i < count && !stop.stop_requested(); ++i) body(tile_at(i));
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
                body(tile_at(i));
            } catch (...) {
                std::lock_guard lock(error_mutex);
                if (!error) error = std::current_exception();
                failed = true;
            }
        }
    };
    {
        std::vector<std::jthread> pool;
        const int n = std::min(threads, count);
        for (int t = 0; t < n; ++t) pool.emplace_back(worker);
    }  // jthreads join here.
    if (error) std::rethrow_exception(error);
}

}  // namespace glint
