#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stop_token>

#include "image/film.h"
#include "image/pixel_window.h"
#include "render/camera.h"
#include "render/integrator.h"
#include "render/pixel_filter.h"

namespace glint {

/// How to render: plain settings, all with usable defaults.
struct RenderOptions {
    int width = 1280;
    int height = 720;
    int spp = 16;       ///< Samples per pixel; the cap with adaptive sampling or a time budget.
    uint64_t seed = 0;  ///< Decorrelates whole images; same seed, same bits.
    int threads = 0;    ///< 0 = all hardware threads.
    int tile_size = 32;
    PixelWindow region;  ///< The frame's pixels to render (the film's size); empty = all.
    /// Each sample's radiance is scaled down so that its largest component is at most this
    /// (pbrt's maxcomponentvalue): tames fireflies at the price of bias (energy is lost).
    float max_sample_value = std::numeric_limits<float>::infinity();
    /// Camera rays that escape contribute radiance 0 and alpha is the coverage; else alpha is 1.
    bool transparent = false;
    /// The radiance of camera rays that escape, seen instead of what the integrator saw there
    /// (the environment, which still lights the scene); unset: the integrator's.
    std::optional<glm::vec3> background;
    FilterKind filter = FilterKind::box;
    float filter_radius = 0.0f;  ///< In pixels; 0 = the filter's default.
    /// Adaptive sampling: > 0 stops a pixel once the relative standard error of its luminance
    /// falls below this (checked every adaptive_batch samples from adaptive_min_samples on).
    float noise_threshold = 0.0f;
    /// > 0: render in passes of time_pass_samples per pixel until a pass ends past this many
    /// seconds (or spp is reached).
    double time_budget = 0.0;
};

/// Adaptive sampling looks at a pixel after every this many samples.
constexpr int adaptive_batch = 16;
/// ... but never before it has this many, so that a few lucky samples cannot end it.
constexpr int adaptive_min_samples = 32;
/// Below this mean luminance the relative error is taken relative to it instead, so that
/// black pixels converge.
constexpr double adaptive_luminance_floor = 0.01;
/// A time-budgeted render adds this many samples per pixel in each pass over the image.
constexpr int time_pass_samples = 4;

/// What a render did, for the closing stats line.
struct RenderStats {
    double seconds = 0.0;
    uint64_t rays = 0;
    uint64_t samples = 0;
    uint64_t dropped_samples = 0;  ///< Samples whose radiance was NaN or infinite.
    int spp = 0;           ///< Samples per pixel asked of every pixel (with a budget: done).
    int passes = 0;        ///< Passes over the image (1 without a time budget).
    bool complete = true;  ///< False when a stop request left tiles unrendered (black).
};

/// Called after each finished tile with the fraction done (0..1], from any worker thread.
using ProgressCallback = std::function<void(double fraction)>;

/// Renders the image: tiles in parallel, each pixel's samples in order, each sample with its
/// own random stream seeded by (seed, x, y, sample index), so the result is bit-identical for
/// any thread count and tile order, and a region's pixels equal those of the whole frame.
/// Adaptive stopping looks at the pixel's own samples only, and a time-budgeted render of N
/// samples per pixel equals the same render with spp = N.
Film render(const Camera& camera, const Integrator& integrator, const RenderOptions& options,
            RenderStats* stats = nullptr, const ProgressCallback& progress = {},
            std::stop_token stop = {});

/// Memory render() needs beyond the Film, per pixel: the running sums a time-budgeted render
/// keeps between passes.
std::size_t render_scratch_bytes_per_pixel(const RenderOptions& options);

}  // namespace glint
