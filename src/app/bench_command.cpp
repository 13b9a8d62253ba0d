#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "base/error.h"
#include "bench/bench_runner.h"
#include "render/framing.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

nlohmann::json to_json(const KernelFigures& f) {
    return {{"build_ms", f.build_ms},
            {"bytes_per_triangle", f.bytes_per_triangle},
            {"primary_mrays", f.primary_mrays},
            {"diffuse_mrays", f.diffuse_mrays},
            {"shadow_mrays", f.shadow_mrays},
            {"render_msamples", f.render_msamples},
            {"render_mrays", f.render_mrays},
            {"hits", {f.primary_hits, f.diffuse_hits, f.shadow_hits}}};
}

/// glint / Embree for throughput and Embree / glint for build time: above 1, glint is ahead.
nlohmann::json ratios(const KernelFigures& g, const KernelFigures& e) {
    auto r = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    return {{"build", r(e.build_ms, g.build_ms)},
            {"primary", r(g.primary_mrays, e.primary_mrays)},
            {"diffuse", r(g.diffuse_mrays, e.diffuse_mrays)},
            {"shadow", r(g.shadow_mrays, e.shadow_mrays)},
            {"render", r(g.render_msamples, e.render_msamples)}};
}

void print_table(const BenchReport& r) {
    std::printf("%s: %zu triangles, %dx%d, %d threads, median of %d", r.scene.c_str(), r.triangles,
                r.width, r.height, r.threads, r.repeat);
    if (r.split_budget > 0.0f) std::printf(", split budget %g", double(r.split_budget));
    std::printf("\n");
    std::printf("rays: %zu primary, %zu diffuse, %zu shadow\n", r.primary_rays, r.diffuse_rays,
                r.shadow_rays);
    const KernelFigures* e = r.embree ? &*r.embree : nullptr;
    std::printf("%-20s %12s %12s %14s\n", "", "glint", e ? "embree" : "(no embree)",
                e ? "ahead by" : "");
    auto row = [&](const char* name, double g, double em, bool lower_is_better) {
        if (!e) return (void)std::printf("%-20s %12.2f\n", name, g);
        const double ratio = lower_is_better ? (g > 0 ? em / g : 0) : (em > 0 ? g / em : 0);
        std::printf("%-20s %12.2f %12.2f %13.2fx\n", name, g, em, ratio);
    };
    const KernelFigures& g = r.glint;
    const KernelFigures none;
    const KernelFigures& em = e ? *e : none;
    row("build ms", g.build_ms, em.build_ms, true);
    row("bytes / triangle", g.bytes_per_triangle, em.bytes_per_triangle, true);
    row("primary Mrays/s", g.primary_mrays, em.primary_mrays, false);
    row("diffuse Mrays/s", g.diffuse_mrays, em.diffuse_mrays, false);
    row("shadow Mrays/s", g.shadow_mrays, em.shadow_mrays, false);
    row("path Msamples/s", g.render_msamples, em.render_msamples, false);
    row("path Mrays/s", g.render_mrays, em.render_mrays, false);
    if (e && (g.primary_hits != e->primary_hits || g.diffuse_hits != e->diffuse_hits ||
              g.shadow_hits != e->shadow_hits))
        std::printf("note: hit counts differ (glint %llu/%llu/%llu, embree %llu/%llu/%llu)\n",
                    (unsigned long long)g.primary_hits, (unsigned long long)g.diffuse_hits,
                    (unsigned long long)g.shadow_hits, (unsigned long long)e->primary_hits,
                    (unsigned long long)e->diffuse_hits, (unsigned long long)e->shadow_hits);
}

}  // namespace

void add_bench_options(CLI::App& bench, BenchArgs& b) {
    bench.add_option("scene", b.scene, "The .gltf or .glb file")->required();
    bench
        .add_option_function<std::string>(
            "--res", [&b](const std::string& s) { parse_resolution(s, b.width, b.height); },
            "Ray sets for a WxH view (default 512x512)")
        ->check(resolution_validator());
    bench.add_option("--threads", b.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, 4096));
    bench.add_option("--camera", b.camera, "Camera: index or node name");
    bench.add_option("--repeat", b.repeat, "Timed repeats after a warm-up; medians are reported")
        ->check(CLI::Range(1, 1000));
    bench.add_flag("--json", b.json, "One JSON object on stdout instead of the table");
    bench
        .add_option("--split-budget", b.split_budget,
                    "Extra pieces per triangle for glint's BVH pre-splitting (0-16, default 0)")
        ->check(CLI::Range(0.0f, 16.0f));
}

int run_bench(const BenchArgs& args) {
    // The kernels race over one triangle array, so instances are written out as triangles.
    LoadOptions load;
    load.threads = args.threads;
    const Scene scene = flattened(load_gltf(args.scene, load));
    for (const std::string& w : scene.warnings) std::cerr << "glint: warning: " << w << '\n';
    BenchSettings settings;
    settings.width = args.width;
    settings.height = args.height;
    settings.threads = args.threads;
    settings.repeat = args.repeat;
    settings.split_budget = args.split_budget;
    const float aspect = float(args.width) / float(args.height);
    const CameraSpec camera =
        scene.cameras.empty() ? framing_camera(scene, {aspect}) : select_camera(scene, args.camera);
    const BenchReport report = run_bench(scene, camera, settings);
    if (!args.json) {
        print_table(report);
        return 0;
    }
    nlohmann::json j = {{"scene", report.scene},
                        {"triangles", report.triangles},
                        {"threads", report.threads},
                        {"res", {report.width, report.height}},
                        {"repeat", report.repeat},
                        {"split_budget", report.split_budget},
                        {"rays", {report.primary_rays, report.diffuse_rays, report.shadow_rays}},
                        {"glint", to_json(report.glint)},
                        {"embree", nullptr},
                        {"ratio", nullptr}};
    if (report.embree) {
        j["embree"] = to_json(*report.embree);
        j["ratio"] = ratios(report.glint, *report.embree);
    }
    std::printf("%s\n", j.dump().c_str());
    return 0;
}

}  // namespace glint
