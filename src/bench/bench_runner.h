#pragma once

#include <optional>
#include <string>

#include "bench/ray_sets.h"
#include "render/camera.h"

namespace glint {

/// One kernel's figures: medians over the repeats.
struct KernelFigures {
    double build_ms = 0;
    double bytes_per_triangle = 0;
    double primary_mrays = 0, diffuse_mrays = 0, shadow_mrays = 0;
    double render_msamples = 0;  ///< The path-traced render at 1 spp, Msamples/s.
    double render_mrays = 0;     ///< The same render's rays (camera, bounce, shadow), Mrays/s.
    uint64_t primary_hits = 0, diffuse_hits = 0, shadow_hits = 0;
};

/// What `glint bench` measured.
struct BenchReport {
    std::string scene;
    std::size_t triangles = 0;
    int threads = 0, width = 0, height = 0, repeat = 0;
    float split_budget = 0.0f;
    std::size_t primary_rays = 0, diffuse_rays = 0, shadow_rays = 0;
    KernelFigures glint;
    std::optional<KernelFigures> embree;  ///< When glint was built with Embree.
    /// Embree in its robust (watertight) mode, when BenchSettings::embree_robust asked for it.
    std::optional<KernelFigures> embree_robust;
};

struct BenchSettings {
    int width = 512, height = 512;
    int threads = 0;  ///< 0 = all cores.
    int repeat = 5;
    uint64_t seed = 7;
    float split_budget = 0.0f;  ///< glint's BVH pre-splitting (BvhOptions::split_budget).
    /// Also race Embree in its robust mode (EmbreeOptions::robust), taking turns with the other
    /// two kernels. Ignored without Embree.
    bool embree_robust = false;
};

/// Builds each kernel and traces the same ray sets with it, repeat times after a warm-up.
BenchReport run_bench(const Scene& scene, const CameraSpec& camera, const BenchSettings& settings);

/// Whether this build can compare against Embree.
bool bench_has_embree();

}  // namespace glint
