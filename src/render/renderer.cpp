#include "render/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "geometry/finite.h"
#include "render/parallel.h"
#include "render/pixel_accumulator.h"

namespace glint {
namespace {

/// Per-tile counters, summed into the shared totals once per tile (no false sharing per ray).
struct Counters {
    uint64_t rays = 0, samples = 0, dropped = 0;
};

/// What every pixel of a render shares.
struct PixelContext {
    const Camera& camera;
    const Integrator& integrator;
    const RenderOptions& options;
    const PixelFilter& filter;
    PixelWindow window;  ///< The frame's pixels being rendered; the film covers exactly these.
};

/// Adaptive sampling's test, made only at batch boundaries and only from the pixel's own
/// samples, so the decision is the same whatever the threads, tiles or passes.
bool converged(const PixelAccumulator& acc, const RenderOptions& options) {
    const uint32_t n = acc.taken();
    if (options.noise_threshold <= 0.0f || n < uint32_t(adaptive_min_samples) ||
        n % adaptive_batch != 0)
        return false;
    const double error = std::sqrt(acc.variance_of_mean().w);
    return error <=
           options.noise_threshold * std::max(acc.mean_luminance(), adaptive_luminance_floor);
}

/// Fills the geometric AOVs of pixel (x, y) from a ray through its centre: unfiltered values
/// of one point, as compositing expects, whatever the samples' positions.
void centre_aovs(const PixelContext& c, const Sampler::PixelSeeds& seeds, int x, int y,
                 FilmPixel& pixel, Counters& counters) {
    Sampler sampler(seeds, 0);
    const glm::vec2 centre = glm::vec2(float(x), float(y)) + 0.5f;
    const SampleResult r = c.integrator.first_hit(c.camera.generate_ray(centre), sampler);
    counters.rays += r.rays;
    pixel.depth = r.depth;
    pixel.normal = r.normal;
    pixel.position = r.position;
}

/// Takes pixel (x, y)'s samples acc.taken() .. target - 1 in order, or fewer once it converged;
/// before the first, the AOVs. A stop request is looked at every adaptive batch, since one
/// adaptive pixel may take tens of thousands of samples.
void sample_pixel(const PixelContext& c, int x, int y, uint32_t target, PixelAccumulator& acc,
                  FilmPixel& pixel, Counters& counters, const std::stop_token& stop) {
    const Sampler::PixelSeeds seeds(c.options.seed, uint32_t(x), uint32_t(y));
    for (uint32_t s = acc.taken(); s < target && !converged(acc, c.options); ++s) {
        if (s % adaptive_batch == 0 && stop.stop_requested()) return;
        if (s == 0) centre_aovs(c, seeds, x, y, pixel, counters);
        Sampler sampler(seeds, s);
        const FilterSample fs = c.filter.sample(sampler.pixel_2d());
        const glm::vec2 film = glm::vec2(float(x), float(y)) + fs.offset;
        const SampleResult r = c.integrator.li(c.camera.generate_ray(film), sampler);
        counters.rays += r.rays;
        ++counters.samples;
        glm::vec3 radiance = r.hit                   ? r.radiance
                             : c.options.transparent ? glm::vec3(0.0f)
                                                     : c.options.background.value_or(r.radiance);
        if (!is_finite(radiance)) {
            ++counters.dropped;
            acc.drop();
            continue;
        }
        const float peak = std::max(radiance.r, std::max(radiance.g, radiance.b));
        if (peak > c.options.max_sample_value) radiance *= c.options.max_sample_value / peak;
        acc.add(radiance, r.hit ? 1.0f : 0.0f, r.albedo, fs.weight);
    }
}

/// Writes the accumulated estimate into the film pixel.
void resolve(const PixelAccumulator& acc, bool transparent, FilmPixel& pixel) {
    pixel.samples = acc.taken();
    pixel.variance = glm::vec3(acc.variance_of_mean());
    if (acc.kept() == 0) return;  // Nothing to average: colour and alpha stay cleared.
    pixel.rgb = acc.mean();
    pixel.alpha = transparent ? acc.coverage() : 1.0f;
    pixel.albedo = acc.albedo();
}

/// One pass over the image, taking every pixel to `target` samples. `state` holds running sums
/// kept across passes; when empty, each pixel starts from nothing. Returns false when a stop
/// request cut the pass short.
bool render_pass(const PixelContext& c, uint32_t target, std::vector<PixelAccumulator>& state,
                 Film& film, Counters& totals, const std::function<void(uint64_t)>& tile_done,
                 std::stop_token stop) {
    const RenderOptions& o = c.options;
    const int threads = o.threads > 0 ? o.threads : hardware_threads();
    std::atomic<uint64_t> pixels_done{0};
    std::mutex totals_mutex;
    const PixelWindow& w = c.window;
    // The frame's own tiles, clipped to the region, so that a region is cut exactly as the full
    // render is (work done per tile stays the same) and pixels keep frame coordinates.
    parallel_for_tiles(
        o.width, o.height, o.tile_size, threads,
        [&](const Tile& frame_tile) {
            const Tile t = intersection(frame_tile, w);
            if (t.empty()) return;
            Counters local;
            int rows = 0;
            // Polled per row (and inside pixels), so that a stop request is honoured within a
            // fraction of a second even at thousands of samples per pixel; a row cut short
            // does not count as done.
            for (int y = t.y0; y < t.y1 && !stop.stop_requested(); ++y) {
                for (int x = t.x0; x < t.x1; ++x) {
                    PixelAccumulator fresh;
                    const int fx = x - w.x0, fy = y - w.y0;  // In the film.
                    PixelAccumulator& acc =
                        state.empty() ? fresh : state[std::size_t(fy) * w.width() + fx];
                    sample_pixel(c, x, y, target, acc, film.at(fx, fy), local, stop);
                    resolve(acc, o.transparent, film.at(fx, fy));
                }
                if (!stop.stop_requested()) ++rows;
            }
            {
                std::lock_guard lock(totals_mutex);
                totals.rays += local.rays;
                totals.samples += local.samples;
                totals.dropped += local.dropped;
            }
            const uint64_t done = pixels_done += uint64_t(t.x1 - t.x0) * uint64_t(rows);
            if (tile_done) tile_done(done);
        },
        stop);
    return pixels_done.load() == w.pixels();
}

}  // namespace

Film render(const Camera& camera, const Integrator& integrator, const RenderOptions& options,
            RenderStats* stats, const ProgressCallback& progress, std::stop_token stop) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
    const PixelWindow frame{0, 0, options.width, options.height};
    const PixelWindow window = options.region.empty() ? frame : options.region;
    if (!frame.contains(window))
        throw std::invalid_argument("render: region " + to_string(window) + " outside the frame");
    Film film(window.width(), window.height());
    const PixelFilter filter(options.filter, options.filter_radius);
    const PixelContext context{camera, integrator, options, filter, window};
    const double total_pixels = double(window.pixels());
    Counters totals;
    bool complete = true;
    int passes = 0;
    uint32_t target = 0;

    if (options.time_budget <= 0.0) {
        // One pass: each pixel takes all its samples at once, its sums live on the stack.
        std::vector<PixelAccumulator> no_state;
        target = uint32_t(options.spp);
        complete = render_pass(
            context, target, no_state, film, totals,
            [&](uint64_t done) {
                if (progress) progress(double(done) / total_pixels);
            },
            stop);
        passes = 1;
    } else {
        // Passes of a fixed number of samples, each finished before the clock is read, so the
        // image is exactly the spp = passes x time_pass_samples render.
        std::vector<PixelAccumulator> state(std::size_t(window.pixels()));
        while (target < uint32_t(options.spp)) {
            target = std::min(target + uint32_t(time_pass_samples), uint32_t(options.spp));
            const uint64_t before = totals.samples;
            complete = render_pass(
                context, target, state, film, totals,
                [&](uint64_t) {
                    if (progress) progress(std::min(1.0, elapsed() / options.time_budget));
                },
                stop);
            ++passes;
            if (!complete || elapsed() >= options.time_budget) break;
            if (totals.samples == before) break;  // Every pixel has converged.
        }
        if (progress && complete) progress(1.0);
    }

    if (stats) {
        stats->seconds = elapsed();
        stats->rays = totals.rays;
        stats->samples = totals.samples;
        stats->dropped_samples = totals.dropped;
        stats->spp = int(target);
        stats->passes = passes;
        stats->complete = complete;
    }
    return film;
}

std::size_t render_scratch_bytes_per_pixel(const RenderOptions& options) {
    return options.time_budget > 0.0 ? sizeof(PixelAccumulator) : 0;
}

}  // namespace glint
