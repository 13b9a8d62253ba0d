#include <unistd.h>
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "accel/wide_bvh.h"
#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/environment_setup.h"
#include "app/interrupt_watcher.h"
#include "app/progress_display.h"
#include "app/render_flags.h"
#include "app/render_settings.h"
#include "app/stage_times.h"
#include "base/error.h"
#include "base/memory.h"
#include "frame/frame_region.h"
#include "image/image_io.h"
#include "render/debug_integrator.h"
#include "render/direct_integrator.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

std::string gib(std::size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f GiB", double(bytes) / double(1ull << 30));
    return text;
}

/// Refuses a render that would not fit in memory, before the kernel's OOM killer decides.
void check_memory(const Scene& scene, const RenderOptions& options, float split_budget) {
    const std::size_t pixels = options.region.pixels();
    // Film and the renderer's scratch, plus the float copy of the channels and OpenImageIO's
    // buffer made when writing.
    const std::size_t image =
        pixels * (sizeof(FilmPixel) + render_scratch_bytes_per_pixel(options) +
                  2 * linear_channel_count * sizeof(float));
    const std::size_t needed =
        WideBvh::estimated_build_bytes(scene.triangles.size(), split_budget) +
        scene.triangles.size() * sizeof(Triangle) + image;
    const std::size_t available = available_memory();
    if (available && needed > available)
        throw Error(scene.source + ": rendering " + std::to_string(options.region.width()) + "x" +
                    std::to_string(options.region.height()) + " needs about " + gib(needed) +
                    " but only " + gib(available) + " of memory is available");
}

/// The scene camera already selected, or one that frames the scene when it has none.
CameraSpec camera_or_framing(const Scene& scene, const CameraSpec* selected,
                             const std::string& selector, float aspect) {
    if (selected) return *selected;
    if (selector != "0")
        throw Error(scene.source + ": no camera '" + selector + "' (the scene has no cameras)");
    return framing_camera(scene.bounds, aspect);
}

/// The integrator --integrator names; area lights live as long as the integrator.
std::unique_ptr<Integrator> make_integrator(const std::string& name, const Tracer& tracer,
                                            const Environment& environment, int max_depth,
                                            const RayCone& cone) {
    if (name == "path")
        return std::make_unique<PathIntegrator>(tracer, environment, max_depth, cone);
    if (name == "direct") return std::make_unique<DirectIntegrator>(tracer, environment, cone);
    const DebugView view = name == "ao"        ? DebugView::ao
                           : name == "normals" ? DebugView::normals
                           : name == "albedo"  ? DebugView::albedo
                                               : DebugView::depth;
    return std::make_unique<DebugIntegrator>(tracer, view, cone);
}

RenderOptions render_options(const RenderArgs& args, glm::ivec2 size) {
    RenderOptions options;
    options.width = size.x;
    options.height = size.y;
    options.spp = args.spp;
    options.seed = args.seed;
    options.threads = args.threads;
    if (args.clamp > 0.0f) options.max_sample_value = args.clamp;
    options.transparent = args.transparent;
    parse_filter(args.filter, options.filter);
    options.filter_radius = args.filter_radius;
    options.noise_threshold = args.noise;
    options.time_budget = args.time;
    return options;
}

/// The closing stats line, and what adaptive sampling and the time budget did.
void print_stats(const RenderArgs& args, const RenderOptions& options, const RenderStats& stats,
                 std::size_t triangles) {
    const double pixels = double(options.region.pixels());
    std::printf(
        "%s: %dx%d, %d spp, %zu triangles, %.2f s, %.3f Msamples/s, %.2f Mrays/s, peak memory "
        "%zu MiB\n",
        args.output.string().c_str(), options.width, options.height, stats.spp, triangles,
        stats.seconds, double(stats.samples) / stats.seconds * 1e-6,
        double(stats.rays) / stats.seconds * 1e-6, peak_memory() >> 20);
    if (options.time_budget > 0.0)
        std::printf("time budget %.3g s: %d passes, %d spp (same image as --spp %d)\n",
                    options.time_budget, stats.passes, stats.spp, stats.spp);
    if (options.noise_threshold > 0.0f)
        std::printf("adaptive sampling: %.1f samples per pixel on average (cap %d)\n",
                    double(stats.samples) / pixels, stats.spp);
    if (stats.dropped_samples)
        std::printf("%llu samples were NaN or infinite and were dropped\n",
                    (unsigned long long)stats.dropped_samples);
}

}  // namespace

void add_render_options(CLI::App& render, RenderArgs& r) {
    render.add_option("scene", r.scene, "The .gltf or .glb file")->required();
    render.add_option("-o,--output", r.output, "Output image; .png (sRGB) or .exr (linear + AOVs)")
        ->required();
    add_render_flags(render, r);
    render.callback([&render, &r] {
        check_output(r.output, {r.scene}, "scene");
        // --spp is the cap of an adaptive or budgeted render; unset, it is not the limit.
        if (render.count("--spp") == 0 && (r.noise > 0.0f || r.time > 0.0)) r.spp = uncapped_spp;
    });
}

int run_render(const RenderArgs& args) {
    const InterruptWatcher interrupt;  // First, so every later thread inherits its signal mask.
    StageTimes stages;
    stages.start("load");
    const Scene scene = load_gltf(args.scene, {args.scene_index});
    for (const std::string& w : scene.warnings) std::cerr << "glint: warning: " << w << '\n';

    const CameraSpec* scene_camera =
        scene.cameras.empty() ? nullptr : &select_camera(scene, args.camera);
    const glm::ivec2 size =
        args.width > 0 ? glm::ivec2(args.width, args.height) : default_resolution(scene_camera);
    RenderOptions options = render_options(args, size);
    const PixelWindow window = render_window(args.region, args.tile, size.x, size.y);
    options.region = window;
    check_memory(scene, options, args.split_budget);
    const Camera camera(
        camera_or_framing(scene, scene_camera, args.camera, float(size.x) / float(size.y)), size.x,
        size.y);

    // Before the BVH build, so that an unreadable map fails fast.
    stages.start("environment");
    const Environment environment = make_environment(args.environment, scene, args.quiet);
    // Recorded before rendering, so the scene's identity is that of the file just loaded.
    const FrameInfo frame{window.x0, window.y0, size.x, size.y,
                          render_settings(args, size.x, size.y)};
    stages.start("bvh");
    BvhOptions bvh_options;
    bvh_options.threads = args.threads;  // --threads bounds the build too.
    bvh_options.split_budget = args.split_budget;
    const WideBvh bvh(scene_triangles(scene), bvh_options);
    stages.start("render");
    const Tracer tracer(scene, bvh);
    const std::unique_ptr<Integrator> integrator =
        make_integrator(args.integrator, tracer, environment, args.max_depth, camera.pixel_cone());

    ProgressDisplay progress(!args.quiet && isatty(STDERR_FILENO));
    RenderStats stats;
    const Film film = render(
        camera, *integrator, options, &stats, [&](double f) { progress.update(f); },
        interrupt.token());
    progress.finish();

    Tonemap curve = Tonemap::neutral;
    parse_tonemap(args.tonemap, curve);
    const DisplaySettings display{args.exposure, curve, args.transparent};
    if (!stats.complete) {
        const int sig = interrupt.signal();
        if (args.save_partial) {
            FrameInfo partial = frame;  // So that glint merge refuses it as a part.
            partial.attributes.emplace_back("glint:partial", "interrupted");
            write_image(film, args.output, display, partial);
        }
        std::cerr << "glint: interrupted by " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << "; "
                  << (args.save_partial ? "partial image written to " + args.output.string()
                                        : std::string("no image written"))
                  << '\n';
        return 128 + sig;
    }
    stages.start("write");
    write_image(film, args.output, display, frame);
    stages.stop();

    if (!args.quiet) {
        if (window != PixelWindow{0, 0, size.x, size.y})
            std::printf("%s: region %s of the frame\n", args.output.string().c_str(),
                        to_string(window).c_str());
        print_stats(args, options, stats, scene.triangles.size());
    }
    if (args.timings) std::printf("%s\n", stages.summary().c_str());
    return 0;
}

}  // namespace glint
