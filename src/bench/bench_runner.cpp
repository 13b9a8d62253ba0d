#include "bench/bench_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <type_traits>
#include <vector>

#include "accel/bvh.h"
#include "accel/wide_bvh.h"
#include "render/parallel.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#ifdef GLINT_HAS_EMBREE
#include "accel/embree_accelerator.h"
#endif

namespace glint {
namespace {

using clock = std::chrono::steady_clock;

/// Median of `repeat` timings of fn(), in seconds, after one untimed warm-up run.
template <typename Fn>
double median_seconds(int repeat, Fn&& fn) {
    fn();
    std::vector<double> times;
    for (int i = 0; i < repeat; ++i) {
        const auto start = clock::now();
        fn();
        times.push_back(std::chrono::duration<double>(clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

/// Traces every ray with query(ray) -> bool (hit) on `threads` threads; returns the hit count.
/// Chunks of 1024 rays keep scheduling cost negligible and each thread's rays contiguous.
template <typename Query>
uint64_t trace_all(const std::vector<Ray>& rays, int threads, Query&& query) {
    std::atomic<uint64_t> hits{0};
    parallel_for_chunks(rays.size(), 1024, threads, [&](std::size_t begin, std::size_t end) {
        uint64_t local = 0;
        for (std::size_t i = begin; i < end; ++i) local += query(rays[i]);
        hits += local;
    });
    return hits;
}

/// The build setting that gives a kernel `threads` build threads.
template <typename Accel>
auto build_threads(int threads) {
    if constexpr (std::is_same_v<Accel, WideBvh>)
        return BvhOptions{.threads = threads};
    else
        return threads;
}

/// Measures one kernel: Accel is the concrete type, so its calls are not virtual.
template <typename Accel, typename Primary>
KernelFigures measure(const Scene& scene, const std::vector<Triangle>& triangles,
                      const RaySets& rays, const CameraSpec& camera_spec,
                      const BenchSettings& settings, int threads, Primary&& primary) {
    KernelFigures f;
    f.build_ms = 1e3 * median_seconds(settings.repeat, [&] {
                     Accel probe(triangles, build_threads<Accel>(threads));
                 });
    const Accel accel(triangles, build_threads<Accel>(threads));
    f.bytes_per_triangle =
        double(accel.memory_bytes()) / double(std::max<std::size_t>(1, triangles.size()));
    auto mrays = [&](const std::vector<Ray>& set, auto&& query, uint64_t& hits) {
        const double s =
            median_seconds(settings.repeat, [&] { hits = trace_all(set, threads, query); });
        return set.empty() ? 0.0 : double(set.size()) / s * 1e-6;
    };
    f.primary_mrays = mrays(
        rays.primary, [&](const Ray& r) { return primary(accel, r); }, f.primary_hits);
    f.diffuse_mrays = mrays(
        rays.diffuse, [&](const Ray& r) { return accel.intersect(r).has_value(); }, f.diffuse_hits);
    f.shadow_mrays = mrays(
        rays.shadow, [&](const Ray& r) { return accel.occluded(r); }, f.shadow_hits);

    const Tracer tracer(scene, accel);
    const Environment environment = default_environment(scene);
    // The full path tracer at its default depth: the workload users run, shading included.
    const PathTracer integrator(tracer, environment, PathOptions{});
    RenderOptions options;
    options.width = settings.width;
    options.height = settings.height;
    options.spp = 1;
    options.threads = threads;
    const Camera camera(camera_spec, settings.width, settings.height);
    RenderStats stats;  // The same rays every repeat: the render is deterministic.
    const double s =
        median_seconds(settings.repeat, [&] { render(camera, integrator, options, &stats); });
    f.render_msamples = double(settings.width) * settings.height / s * 1e-6;
    f.render_mrays = double(stats.rays) / s * 1e-6;
    return f;
}

}  // namespace

bool bench_has_embree() {
#ifdef GLINT_HAS_EMBREE
    return true;
#else
    return false;
#endif
}

BenchReport run_bench(const Scene& scene, const CameraSpec& camera_spec,
                      const BenchSettings& settings) {
    BenchReport report;
    report.scene = scene.source;
    report.triangles = scene.triangles.size();
    report.threads = settings.threads > 0 ? settings.threads : hardware_threads();
    report.width = settings.width;
    report.height = settings.height;
    report.repeat = settings.repeat;

    const std::vector<Triangle> triangles = scene_triangles(scene);
    const Camera camera(camera_spec, settings.width, settings.height);
    const RaySets rays = make_ray_sets(scene, Bvh(triangles), camera, settings.width,
                                       settings.height, settings.seed);
    report.primary_rays = rays.primary.size();
    report.diffuse_rays = rays.diffuse.size();
    report.shadow_rays = rays.shadow.size();

    report.glint =
        measure<WideBvh>(scene, triangles, rays, camera_spec, settings, report.threads,
                         [](const WideBvh& a, const Ray& r) { return a.intersect(r).has_value(); });
#ifdef GLINT_HAS_EMBREE
    report.embree =
        measure<EmbreeAccelerator>(scene, triangles, rays, camera_spec, settings, report.threads,
                                   [](const EmbreeAccelerator& a, const Ray& r) {
                                       return a.intersect_coherent(r).has_value();
                                   });
#endif
    return report;
}

}  // namespace glint
