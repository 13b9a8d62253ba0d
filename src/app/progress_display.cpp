#include "app/progress_display.h"

#include <cstdio>

namespace glint {

ProgressDisplay::ProgressDisplay(bool enabled)
    : enabled_(enabled), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressDisplay::update(double fraction) {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1.0 && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r%5.1f%%  elapsed %.1fs  ETA %.1fs   ", 100.0 * fraction, elapsed, eta);
    std::fflush(stderr);
}

void ProgressDisplay::finish() {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%50s\r", "");
    std::fflush(stderr);
}

}  // namespace glint
