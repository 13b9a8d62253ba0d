#include "bench/bench_runner.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "accel/bvh.h"
#include "accel/wide_bvh.h"
#include "bench/alternating_medians.h"
#include "render/parallel.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#ifdef GLINT_HAS_EMBREE
#include "accel/embree_accelerator.h"
#endif

namespace glint {
namespace {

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

/// One kernel's workloads over the scene, ready to be timed.
class KernelWorkloads {
  public:
    virtual ~KernelWorkloads() = default;
    virtual void build() const = 0;  ///< A build from scratch, thrown away.
    virtual std::size_t memory_bytes() const = 0;
    virtual uint64_t primary() const = 0;  ///< Hits among the ray set.
    virtual uint64_t diffuse() const = 0;
    virtual uint64_t shadow() const = 0;
    virtual RenderStats render_frame() const = 0;  ///< The path-traced render at 1 spp.
};

/// The workloads of one kernel: Accel is the concrete type, so its calls are not virtual; Build
/// is its build options (BvhOptions, EmbreeOptions).
template <typename Accel, typename Build, typename Primary>
class KernelWorkloadsFor final : public KernelWorkloads {
  public:
    KernelWorkloadsFor(const Scene& scene, const std::vector<Triangle>& triangles,
                       const RaySets& rays, const CameraSpec& camera_spec,
                       const BenchSettings& settings, int threads, const Build& build,
                       Primary primary)
        : triangles_(triangles),
          rays_(rays),
          threads_(threads),
          primary_(primary),
          build_(build),
          accel_(triangles, build_),
          tracer_(scene, accel_),
          environment_(clay_environment(scene)),
          // The full path tracer at its default depth: the workload users run, shading included.
          integrator_(tracer_, environment_, PathOptions{}),
          camera_(camera_spec, settings.width, settings.height) {
        options_.width = settings.width;
        options_.height = settings.height;
        options_.spp = 1;
        options_.threads = threads;
    }

    void build() const override { Accel probe(triangles_, build_); }
    std::size_t memory_bytes() const override { return accel_.memory_bytes(); }
    uint64_t primary() const override {
        return trace_all(rays_.primary, threads_,
                         [&](const Ray& r) { return primary_(accel_, r); });
    }
    uint64_t diffuse() const override {
        return trace_all(rays_.diffuse, threads_,
                         [&](const Ray& r) { return accel_.intersect(r).has_value(); });
    }
    uint64_t shadow() const override {
        return trace_all(rays_.shadow, threads_, [&](const Ray& r) { return accel_.occluded(r); });
    }
    RenderStats render_frame() const override {
        RenderStats stats;  // The same rays every repeat: the render is deterministic.
        render(camera_, integrator_, options_, &stats);
        return stats;
    }

  private:
    const std::vector<Triangle>& triangles_;
    const RaySets& rays_;
    int threads_;
    Primary primary_;
    Build build_;
    Accel accel_;
    Tracer tracer_;
    Environment environment_;
    PathIntegrator integrator_;
    Camera camera_;
    RenderOptions options_;
};

template <typename Accel, typename Build, typename Primary>
std::unique_ptr<KernelWorkloads> make_workloads(const Scene& scene,
                                                const std::vector<Triangle>& triangles,
                                                const RaySets& rays, const CameraSpec& camera,
                                                const BenchSettings& settings, int threads,
                                                const Build& build, Primary primary) {
    return std::make_unique<KernelWorkloadsFor<Accel, Build, Primary>>(
        scene, triangles, rays, camera, settings, threads, build, primary);
}

/// Measures every kernel, workload after workload, the kernels taking turns within each.
std::vector<KernelFigures> measure(const std::vector<std::unique_ptr<KernelWorkloads>>& kernels,
                                   const RaySets& rays, const BenchSettings& settings,
                                   std::size_t triangles) {
    std::vector<KernelFigures> f(kernels.size());
    auto each = [&](auto&& fn) {
        std::vector<std::function<void()>> runs;
        for (std::size_t k = 0; k < kernels.size(); ++k)
            runs.push_back([&, k] { fn(k, *kernels[k]); });
        return alternating_medians(settings.repeat, runs);
    };
    auto mrays = [](std::size_t n, double s) { return n == 0 ? 0.0 : double(n) / s * 1e-6; };

    std::vector<double> s = each([](std::size_t, const KernelWorkloads& w) { w.build(); });
    for (std::size_t k = 0; k < kernels.size(); ++k) {
        f[k].build_ms = 1e3 * s[k];
        f[k].bytes_per_triangle =
            double(kernels[k]->memory_bytes()) / double(std::max<std::size_t>(1, triangles));
    }
    s = each([&](std::size_t k, const KernelWorkloads& w) { f[k].primary_hits = w.primary(); });
    for (std::size_t k = 0; k < kernels.size(); ++k)
        f[k].primary_mrays = mrays(rays.primary.size(), s[k]);
    s = each([&](std::size_t k, const KernelWorkloads& w) { f[k].diffuse_hits = w.diffuse(); });
    for (std::size_t k = 0; k < kernels.size(); ++k)
        f[k].diffuse_mrays = mrays(rays.diffuse.size(), s[k]);
    s = each([&](std::size_t k, const KernelWorkloads& w) { f[k].shadow_hits = w.shadow(); });
    for (std::size_t k = 0; k < kernels.size(); ++k)
        f[k].shadow_mrays = mrays(rays.shadow.size(), s[k]);
    std::vector<RenderStats> stats(kernels.size());
    s = each([&](std::size_t k, const KernelWorkloads& w) { stats[k] = w.render_frame(); });
    for (std::size_t k = 0; k < kernels.size(); ++k) {
        f[k].render_msamples = double(settings.width) * settings.height / s[k] * 1e-6;
        f[k].render_mrays = double(stats[k].rays) / s[k] * 1e-6;
    }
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
    report.split_budget = settings.split_budget;

    const std::vector<Triangle> triangles = geometry_triangles(scene);
    const Camera camera(camera_spec, settings.width, settings.height);
    const RaySets rays = make_ray_sets(scene, Bvh(triangles), camera, settings.width,
                                       settings.height, settings.seed);
    report.primary_rays = rays.primary.size();
    report.diffuse_rays = rays.diffuse.size();
    report.shadow_rays = rays.shadow.size();

    std::vector<std::unique_ptr<KernelWorkloads>> kernels;
    kernels.push_back(make_workloads<WideBvh>(
        scene, triangles, rays, camera_spec, settings, report.threads,
        BvhOptions{.threads = report.threads, .split_budget = settings.split_budget},
        [](const WideBvh& a, const Ray& r) { return a.intersect(r).has_value(); }));
#ifdef GLINT_HAS_EMBREE
    auto embree_primary = [](const EmbreeAccelerator& a, const Ray& r) {
        return a.intersect_coherent(r).has_value();
    };
    kernels.push_back(make_workloads<EmbreeAccelerator>(
        scene, triangles, rays, camera_spec, settings, report.threads,
        EmbreeOptions{.threads = report.threads}, embree_primary));
    if (settings.embree_robust)
        kernels.push_back(make_workloads<EmbreeAccelerator>(
            scene, triangles, rays, camera_spec, settings, report.threads,
            EmbreeOptions{.threads = report.threads, .robust = true}, embree_primary));
#endif
    const std::vector<KernelFigures> figures = measure(kernels, rays, settings, triangles.size());
    report.glint = figures[0];
    if (figures.size() > 1) report.embree = figures[1];
    if (figures.size() > 2) report.embree_robust = figures[2];
    return report;
}

}  // namespace glint
