#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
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
#include "app/render_outputs.h"
#include "app/render_settings.h"
#include "app/stage_times.h"
#include "base/error.h"
#include "base/memory.h"
#include "frame/frame_region.h"
#include "image/image_io.h"
#include "render/debug_integrator.h"
#include "render/direct_integrator.h"
#include "render/framing.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#include "render/sampling.h"
#include "render/studio.h"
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
void print_stats(const std::filesystem::path& output, const RenderOptions& options,
                 const RenderStats& stats, std::size_t triangles) {
    const double pixels = double(options.region.pixels());
    std::printf(
        "%s: %dx%d, %d spp, %zu triangles, %.2f s, %.3f Msamples/s, %.2f Mrays/s, peak memory "
        "%zu MiB\n",
        output.string().c_str(), options.width, options.height, stats.spp, triangles, stats.seconds,
        double(stats.samples) / stats.seconds * 1e-6, double(stats.rays) / stats.seconds * 1e-6,
        peak_memory() >> 20);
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

/// The view of the scene: its selected camera (moved to frame the model with --fit), else the
/// automatic framing. With a turntable, fitted so that every turn of the orbit stays in frame.
CameraSpec choose_view(const RenderArgs& args, const Scene& scene, const CameraSpec* selected,
                       float aspect, std::span<const float> turns) {
    const FitOptions fit{aspect, 0.9f, turns};
    if (selected) return args.fit ? fit_camera(*selected, scene, fit) : *selected;
    if (args.camera != "0")
        throw Error(scene.source + ": no camera '" + args.camera + "' (the scene has no cameras)");
    return framing_camera(scene, fit);
}

/// What escaped camera rays show: --background's colour, the studio's grey backdrop behind
/// the default lighting (for the path and direct integrators; debugging views keep black
/// misses), else the environment itself.
std::optional<glm::vec3> background_radiance(const RenderArgs& args) {
    using Kind = BackgroundArgs::Kind;
    if (args.background.kind == Kind::color) return args.background.color;
    const bool shaded = args.integrator == "path" || args.integrator == "direct";
    if (args.background.kind == Kind::automatic &&
        args.environment.kind == EnvironmentArgs::Kind::scene_default && shaded)
        return glm::vec3(studio_backdrop);
    return std::nullopt;
}

/// Renders one scene to args.output (a frame pattern with --turntable). Returns the exit code;
/// throws Error.
int render_scene(const RenderArgs& args, const InterruptWatcher& interrupt) {
    StageTimes stages;
    stages.start("load");
    const Scene scene = load_gltf(args.scene, {.scene = args.scene_index,
                                               .anim_time = args.anim_time,
                                               .animation = args.animation,
                                               .variant = args.variant,
                                               .memory_budget = 0});
    for (const std::string& w : scene.warnings) std::cerr << "glint: warning: " << w << '\n';

    const CameraSpec* scene_camera =
        scene.cameras.empty() ? nullptr : &select_camera(scene, args.camera);
    const glm::ivec2 size =
        args.width > 0 ? glm::ivec2(args.width, args.height) : default_resolution(scene_camera);
    RenderOptions options = render_options(args, size);
    const PixelWindow window = render_window(args.region, args.tile, size.x, size.y);
    options.region = window;
    options.background = background_radiance(args);
    check_memory(scene, options, args.split_budget);
    const int frames = std::max(args.turntable, 1);
    std::vector<float> turns;
    for (int k = 0; k < args.turntable; ++k) turns.push_back(2.0f * pi * float(k) / float(frames));
    const CameraSpec view =
        choose_view(args, scene, scene_camera, float(size.x) / float(size.y), turns);

    // Before the BVH build, so that an unreadable map fails fast. Only the studio turns with the
    // camera; a map or the sky stays where the user put it.
    stages.start("environment");
    const bool follows_camera = args.environment.kind == EnvironmentArgs::Kind::scene_default;
    const Environment first_environment =
        make_environment(args.environment, camera_yaw_degrees(view));
    stages.start("bvh");
    BvhOptions bvh_options;
    bvh_options.threads = args.threads;  // --threads bounds the build too.
    bvh_options.split_budget = args.split_budget;
    const WideBvh bvh(scene_triangles(scene), bvh_options);
    const Tracer tracer(scene, bvh);
    // Recorded before rendering, so the scene's identity is that of the file just loaded.
    const ImageAttributes settings = render_settings(args, size.x, size.y);

    Tonemap curve = Tonemap::neutral;
    parse_tonemap(args.tonemap, curve);
    const DisplaySettings display{args.exposure, curve, args.transparent};
    for (int k = 0; k < frames; ++k) {
        const CameraSpec spec = args.turntable ? orbit_camera(view, scene, turns[k]) : view;
        const std::filesystem::path output =
            args.turntable ? frame_file(args.output, k, frames) : args.output;
        stages.start("environment");
        const Environment environment =
            follows_camera && k > 0 ? make_environment(args.environment, camera_yaw_degrees(spec))
                                    : first_environment;
        FrameInfo frame{window.x0, window.y0, size.x, size.y, settings};
        for (auto& attribute : camera_attributes(spec)) frame.attributes.push_back(attribute);
        if (args.turntable)
            frame.attributes.emplace_back("glint:turntable_frame", std::to_string(k));
        stages.start("render");
        const Camera camera(spec, size.x, size.y);
        const std::unique_ptr<Integrator> integrator = make_integrator(
            args.integrator, tracer, environment, args.max_depth, camera.pixel_cone());
        ProgressDisplay progress(!args.quiet && isatty(STDERR_FILENO));
        RenderStats stats;
        const Film film = render(
            camera, *integrator, options, &stats, [&](double f) { progress.update(f); },
            interrupt.token());
        progress.finish();
        if (!stats.complete) {
            const int sig = interrupt.signal();
            if (args.save_partial) {
                frame.attributes.emplace_back("glint:partial", "interrupted");  // merge refuses it.
                write_image(film, output, display, frame);
            }
            std::cerr << "glint: interrupted by " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << "; "
                      << (args.save_partial ? "partial image written to " + output.string()
                                            : std::string("no image written"))
                      << '\n';
            return 128 + sig;
        }
        stages.start("write");
        write_image(film, output, display, frame);
        stages.stop();
        if (!args.quiet) {
            if (window != PixelWindow{0, 0, size.x, size.y})
                std::printf("%s: region %s of the frame\n", output.string().c_str(),
                            to_string(window).c_str());
            print_stats(output, options, stats, scene.triangles.size());
        }
    }
    if (args.timings) std::printf("%s\n", stages.summary().c_str());
    return 0;
}

/// Renders each scene of a batch to its file in the output folder: a scene that fails is
/// reported in one line and the others still render. Exit 0 when all rendered, else 1 (2 when
/// a failure was a usage error), 128 + the signal when interrupted.
int render_batch(const RenderArgs& args, const InterruptWatcher& interrupt) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    int code = 0, failed = 0;
    const int count = int(args.scenes.size());
    for (int i = 0; i < count; ++i) {
        RenderArgs one = args;
        one.scene = args.scenes[std::size_t(i)];
        one.output = batch_file(args.output, one.scene, args.format);
        try {
            const int result = render_scene(one, interrupt);
            if (result > 2) return result;  // Interrupted: stop the batch.
        } catch (const UsageError& e) {
            std::cerr << "glint: error: " << e.what() << '\n';
            code = 2;
            ++failed;
        } catch (const Error& e) {
            std::cerr << "glint: error: " << e.what() << '\n';
            code = std::max(code, 1);
            ++failed;
        }
        if (!args.quiet) {
            const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            std::fprintf(stderr, "glint: %d of %d files done, %.1f s, ETA %.1f s\n", i + 1, count,
                         elapsed, elapsed / (i + 1) * (count - i - 1));
        }
    }
    if (!args.quiet || failed)
        std::printf("batch: %d of %d scenes rendered to %s, %d failed\n", count - failed, count,
                    args.output.string().c_str(), failed);
    return code;
}

}  // namespace

void add_render_options(CLI::App& render, RenderArgs& r) {
    render
        .add_option("scenes", r.scenes,
                    "The .gltf or .glb files (several: a batch into -o FOLDER/)")
        ->required();
    render
        .add_option("-o,--output", r.output,
                    "Output image; .png (sRGB) or .exr (linear + AOVs); a folder for a batch")
        ->required();
    add_render_flags(render, r);
    render.callback([&render, &r] {
        namespace fs = std::filesystem;
        const std::string out = r.output.string();
        std::error_code ec;
        r.batch = r.scenes.size() > 1 || (!out.empty() && out.back() == '/') ||
                  fs::is_directory(r.output, ec);
        if (r.batch) {
            const std::string problem = batch_problem(r.output, r.scenes);
            if (!problem.empty()) throw CLI::ValidationError("-o", problem);
        } else {
            if (render.count("--format"))
                throw CLI::ValidationError(
                    "--format",
                    "only for a batch (-o FOLDER/); the extension of -o chooses the type");
            r.scene = r.scenes.front();
            check_output(r.output, {r.scene}, "scene");
        }
        // --spp is the cap of an adaptive or budgeted render; unset, it is not the limit.
        if (render.count("--spp") == 0 && (r.noise > 0.0f || r.time > 0.0)) r.spp = uncapped_spp;
    });
}

int run_render(const RenderArgs& args) {
    const InterruptWatcher interrupt;  // First, so every later thread inherits its signal mask.
    return args.batch ? render_batch(args, interrupt) : render_scene(args, interrupt);
}

}  // namespace glint
