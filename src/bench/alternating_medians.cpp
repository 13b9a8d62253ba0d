#include "bench/alternating_medians.h"

#include <algorithm>
#include <chrono>

namespace glint {

std::vector<double> alternating_medians(int repeat,
                                        const std::vector<std::function<void()>>& runs) {
    using clock = std::chrono::steady_clock;
    for (const auto& run : runs) run();
    std::vector<std::vector<double>> times(runs.size());
    for (int i = 0; i < repeat; ++i)
        for (std::size_t k = 0; k < runs.size(); ++k) {
            const auto start = clock::now();
            runs[k]();
            times[k].push_back(std::chrono::duration<double>(clock::now() - start).count());
        }
    std::vector<double> medians;
    for (auto& t : times) {
        std::sort(t.begin(), t.end());
        medians.push_back(t.empty() ? 0.0 : t[t.size() / 2]);
    }
    return medians;
}

}  // namespace glint
