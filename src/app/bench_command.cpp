#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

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

/// Whether two kernels' figures report the same hits.
bool same_hits(const KernelFigures& a, const KernelFigures& b) {
    return a.primary_hits == b.primary_hits && a.diffuse_hits == b.diffuse_hits &&
           a.shadow_hits == b.shadow_hits;
}

void print_table(const BenchReport& r) {
    std::printf("%s: %zu triangles, %dx%d, %d threads, median of %d", r.scene.c_str(), r.triangles,
                r.width, r.height, r.threads, r.repeat);
    if (r.split_budget > 0.0f) std::printf(", split budget %g", double(r.split_budget));
    std::printf("\n");
    std::printf("rays: %zu primary, %zu diffuse, %zu shadow\n", r.primary_rays, r.diffuse_rays,
                r.shadow_rays);
    // glint, then each Embree measured, then how far glint is ahead of each.
    struct Column {
        const char* name;
        const char* ratio_name;  ///< The heading of glint's lead over it, beside another Embree.
        const KernelFigures* figures;
    };
    std::vector<Column> others;
    if (r.embree) others.push_back({"embree", "vs embree", &*r.embree});
    if (r.embree_robust) others.push_back({"embree robust", "vs robust", &*r.embree_robust});
    std::printf("%-20s %12s", "", "glint");
    for (const Column& c : others) std::printf(" %14s", c.name);
    if (others.empty()) std::printf(" %14s", "(no embree)");
    for (const Column& c : others)
        std::printf(" %14s", others.size() > 1 ? c.ratio_name : "ahead by");
    std::printf("\n");
    auto row = [&](const char* name, double KernelFigures::*field, bool lower_is_better) {
        const double g = r.glint.*field;
        std::printf("%-20s %12.2f", name, g);
        for (const Column& c : others) std::printf(" %14.2f", c.figures->*field);
        for (const Column& c : others) {
            const double e = c.figures->*field;
            const double ratio = lower_is_better ? (g > 0 ? e / g : 0) : (e > 0 ? g / e : 0);
            std::printf(" %13.2fx", ratio);
        }
        std::printf("\n");
    };
    row("build ms", &KernelFigures::build_ms, true);
    row("bytes / triangle", &KernelFigures::bytes_per_triangle, true);
    row("primary Mrays/s", &KernelFigures::primary_mrays, false);
    row("diffuse Mrays/s", &KernelFigures::diffuse_mrays, false);
    row("shadow Mrays/s", &KernelFigures::shadow_mrays, false);
    row("path Msamples/s", &KernelFigures::render_msamples, false);
    row("path Mrays/s", &KernelFigures::render_mrays, false);
    for (const Column& c : others) {
        const KernelFigures& g = r.glint;
        const KernelFigures& e = *c.figures;
        if (same_hits(g, e)) continue;
        std::printf("note: hit counts differ (glint %llu/%llu/%llu, %s %llu/%llu/%llu)\n",
                    (unsigned long long)g.primary_hits, (unsigned long long)g.diffuse_hits,
                    (unsigned long long)g.shadow_hits, c.name, (unsigned long long)e.primary_hits,
                    (unsigned long long)e.diffuse_hits, (unsigned long long)e.shadow_hits);
    }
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
    bench.add_flag("--embree-robust", b.embree_robust,
                   "Also race Embree in its robust (watertight) mode, as Cycles uses it");
}

int run_bench(const BenchArgs& args) {
    if (args.embree_robust && !bench_has_embree())
        throw UsageError(
            "--embree-robust needs Embree 3, and this build has none (install "
            "libembree-dev and configure again)");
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
    settings.embree_robust = args.embree_robust;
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
                        {"ratio", nullptr},
                        {"embree_robust", nullptr},
                        {"ratio_robust", nullptr}};
    if (report.embree) {
        j["embree"] = to_json(*report.embree);
        j["ratio"] = ratios(report.glint, *report.embree);
    }
    if (report.embree_robust) {
        j["embree_robust"] = to_json(*report.embree_robust);
        j["ratio_robust"] = ratios(report.glint, *report.embree_robust);
    }
    std::printf("%s\n", j.dump().c_str());
    return 0;
}

}  // namespace glint
