#include "render/renderer.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "render/parallel.h"
#include "render/sampling.h"

namespace glint {
namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// Per-tile counters, summed into the shared totals once per tile (no false sharing per ray).
struct Counters {
    uint64_t rays = 0, samples = 0, dropped = 0;
};

void render_pixel(const Camera& camera, const Integrator& integrator, const RenderOptions& options,
                  int x, int y, FilmPixel& pixel, Counters& counters) {
    glm::vec3 sum(0.0f), albedo_sum(0.0f);
    int hits = 0, kept = 0;
    for (int s = 0; s < options.spp; ++s) {
        const glm::vec2 film = glm::vec2(float(x), float(y)) + pixel_sample_offset(uint32_t(s));
        Rng rng(options.seed, uint32_t(x), uint32_t(y), uint32_t(s));
        const SampleResult r = integrator.li(camera.generate_ray(film), rng);
        counters.rays += r.rays;
        if (s == 0) {  // The centre sample defines the geometric AOVs.
            pixel.depth = r.depth;
            pixel.normal = r.normal;
        }
        if (!finite(r.radiance)) {
            ++counters.dropped;
            continue;
        }
        sum += r.radiance;
        albedo_sum += r.albedo;
        hits += r.hit;
        ++kept;
    }
    counters.samples += uint64_t(options.spp);
    if (kept > 0) {
        pixel.rgb = sum / float(kept);
        pixel.albedo = albedo_sum / float(kept);
        pixel.alpha = float(hits) / float(kept);
    }
}

}  // namespace

Film render(const Camera& camera, const Integrator& integrator, const RenderOptions& options,
            RenderStats* stats, const ProgressCallback& progress, std::stop_token stop) {
    const auto start = std::chrono::steady_clock::now();
    const PixelWindow frame{0, 0, options.width, options.height};
    const PixelWindow window = options.region.empty() ? frame : options.region;
    if (!frame.contains(window))
        throw std::invalid_argument("render: region " + to_string(window) + " outside the frame");
    Film film(window.width(), window.height());
    const int threads = options.threads > 0 ? options.threads : hardware_threads();
    const double total_pixels = double(window.pixels());
    std::atomic<uint64_t> pixels_done{0};
    Counters totals;
    std::mutex totals_mutex;

    // The frame's own tiles, clipped to the region, so that a region is cut exactly as the full
    // render is (work done per tile stays the same) and pixels keep frame coordinates.
    parallel_for_tiles(
        options.width, options.height, options.tile_size, threads,
        [&](const Tile& frame_tile) {
            const Tile t = intersection(frame_tile, window);
            if (t.empty()) return;
            Counters local;
            int rows = 0;
            // Polled per row, so that a stop request is honoured within a fraction of a second
            // even at thousands of samples per pixel.
            for (int y = t.y0; y < t.y1 && !stop.stop_requested(); ++y, ++rows)
                for (int x = t.x0; x < t.x1; ++x)
                    render_pixel(camera, integrator, options, x, y,
                                 film.at(x - window.x0, y - window.y0), local);
            {
                std::lock_guard lock(totals_mutex);
                totals.rays += local.rays;
                totals.samples += local.samples;
                totals.dropped += local.dropped;
            }
            const uint64_t done = pixels_done += uint64_t(t.x1 - t.x0) * uint64_t(rows);
            if (progress) progress(double(done) / total_pixels);
        },
        stop);

    if (stats) {
        stats->seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        stats->rays = totals.rays;
        stats->samples = totals.samples;
        stats->dropped_samples = totals.dropped;
        stats->complete = double(pixels_done.load()) == total_pixels;
    }
    return film;
}

}  // namespace glint
