#pragma once

#include <cstdint>
#include <functional>
#include <stop_token>

#include "image/film.h"
#include "image/pixel_window.h"
#include "render/camera.h"
#include "render/integrator.h"

namespace glint {

/// How to render: plain settings, all with usable defaults.
struct RenderOptions {
    int width = 1280;
    int height = 720;
    int spp = 16;       ///< Samples per pixel.
    uint64_t seed = 0;  ///< Decorrelates whole images; same seed, same bits.
    int threads = 0;    ///< 0 = all hardware threads.
    int tile_size = 32;
    PixelWindow region;  ///< The frame's pixels to render (the film's size); empty = all.
};

/// What a render did, for the closing stats line.
struct RenderStats {
    double seconds = 0.0;
    uint64_t rays = 0;
    uint64_t samples = 0;
    uint64_t dropped_samples = 0;  ///< Samples whose radiance was NaN or infinite.
    bool complete = true;          ///< False when a stop request left tiles unrendered (black).
};

/// Called after each finished tile with the fraction done (0..1], from any worker thread.
using ProgressCallback = std::function<void(double fraction)>;

/// Renders the image: tiles in parallel, each pixel's samples in order, each sample with its
/// own random stream seeded by (seed, x, y, sample index), so the result is bit-identical for
/// any thread count and tile order, and a region's pixels equal those of the whole frame.
Film render(const Camera& camera, const Integrator& integrator, const RenderOptions& options,
            RenderStats* stats = nullptr, const ProgressCallback& progress = {},
            std::stop_token stop = {});

}  // namespace glint
