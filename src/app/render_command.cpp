#include <unistd.h>
#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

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
#include "render/area_lights.h"
#include "render/debug_integrator.h"
#include "render/direct_integrator.h"
#include "render/framing.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#include "render/sampling.h"
#include "render/scene_bvh.h"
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
        estimated_accelerator_bytes(scene, split_budget) + AreaLights::bytes_for(scene) + image;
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

/// The automatic view of an animated render: one camera that frames the played animation's
/// poses at 17 times from its start to its end, so that a sequence's view stays put (it does
/// not follow or zoom with the model) and a frame rendered alone with --anim-time is seen from
/// where its sequence sees it. Leaves `animated` posed at `time`.
CameraSpec animation_view(AnimatedGltf& animated, double time, float aspect) {
    PoseFit fit(automatic_camera(), {aspect, 0.9f, {}});
    const double duration = animated.animation_duration();
    constexpr int intervals = 16;
    for (int k = 0; k <= intervals; ++k) {
        animated.pose(duration * k / intervals);
        fit.add(animated.scene());
    }
    animated.pose(time);
    return fit.camera();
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

/// The times to pose the scene at, one per frame: none (the file's own transforms),
/// --anim-time's, or frame / fps for each frame of --frames.
std::vector<std::optional<double>> pose_times(const RenderArgs& args) {
    if (!args.frames) return {args.anim_time};
    std::vector<std::optional<double>> out;
    for (int f = args.frames->first; f <= args.frames->last; ++f)
        out.push_back(double(f) / args.fps);
    return out;
}

/// "once", "twice", "N times".
std::string times_text(int n) {
    return n == 1 ? "once" : n == 2 ? "twice" : std::to_string(n) + " times";
}

/// Prints the scene's warnings from the `printed`-th on; returns how many there are now.
std::size_t print_warnings(const Scene& scene, std::size_t printed) {
    for (std::size_t i = printed; i < scene.warnings.size(); ++i)
        std::cerr << "glint: warning: " << scene.warnings[i] << '\n';
    return scene.warnings.size();
}

/// glint:anim_time as the render flags record it for a frame posed at `time`.
std::string anim_time_attribute(const RenderArgs& args, std::optional<double> time) {
    RenderArgs at = args;
    at.anim_time = time;
    for (const RenderFlag& flag : render_flags())
        if (flag.name == "anim-time") return flag.record(at, {0, 0});
    return "";
}

/// What every image of one `glint render` shares: the settings, the film and the display.
struct ImageJob {
    const RenderArgs& args;
    const RenderOptions& options;
    const DisplaySettings& display;
    glm::ivec2 size;
    const InterruptWatcher& interrupt;
    StageTimes& stages;
};

/// Renders one view of the traced scene to `output` and prints its stats. Returns the exit
/// code when interrupted, else nothing.
std::optional<int> render_image(const ImageJob& job, const Tracer& tracer,
                                const Environment& environment, const CameraSpec& spec,
                                FrameInfo frame, const std::filesystem::path& output) {
    const RenderArgs& args = job.args;
    for (auto& attribute : camera_attributes(spec)) frame.attributes.push_back(attribute);
    job.stages.start("render");
    const Camera camera(spec, job.size.x, job.size.y);
    const std::unique_ptr<Integrator> integrator =
        make_integrator(args.integrator, tracer, environment, args.max_depth, camera.pixel_cone());
    ProgressDisplay progress(!args.quiet && isatty(STDERR_FILENO));
    RenderStats stats;
    const Film film = render(
        camera, *integrator, job.options, &stats, [&](double f) { progress.update(f); },
        job.interrupt.token());
    progress.finish();
    if (!stats.complete) {
        const int sig = job.interrupt.signal();
        if (args.save_partial) {
            frame.attributes.emplace_back("glint:partial", "interrupted");  // merge refuses it.
            write_image(film, output, job.display, frame);
        }
        std::cerr << "glint: interrupted by " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << "; "
                  << (args.save_partial ? "partial image written to " + output.string()
                                        : std::string("no image written"))
                  << '\n';
        return 128 + sig;
    }
    job.stages.start("write");
    write_image(film, output, job.display, frame);
    job.stages.stop();
    if (!args.quiet) {
        const PixelWindow window = job.options.region;
        if (window != PixelWindow{0, 0, job.size.x, job.size.y})
            std::printf("%s: region %s of the frame\n", output.string().c_str(),
                        to_string(window).c_str());
        print_stats(output, job.options, stats, drawn_triangles(tracer.scene()));
    }
    return std::nullopt;
}

/// Renders one scene to args.output: one image, a turntable's views or an animation's frames
/// (both into -o's run of #). A sequence loads the file once and re-poses it per frame, each
/// frame's image the same bits as --anim-time F / fps gives. Returns the exit code; throws
/// Error.
int render_scene(const RenderArgs& args, const InterruptWatcher& interrupt) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    StageTimes stages;
    stages.start("load");
    const std::vector<std::optional<double>> times = pose_times(args);
    AnimatedGltf animated(args.scene, {.scene = args.scene_index,
                                       .anim_time = times.front(),
                                       .animation = args.animation,
                                       .variant = args.variant,
                                       .memory_budget = 0,
                                       .threads = args.threads});
    std::size_t warned = print_warnings(animated.scene(), 0);

    const Scene& scene = animated.scene();
    const glm::ivec2 size =
        args.width > 0 ? glm::ivec2(args.width, args.height)
                       : default_resolution(
                             scene.cameras.empty() ? nullptr : &select_camera(scene, args.camera));
    RenderOptions options = render_options(args, size);
    options.region = render_window(args.region, args.tile, size.x, size.y);
    options.background = background_radiance(args);
    check_memory(scene, options, args.split_budget);
    const int views = std::max(args.turntable, 1);
    std::vector<float> turns;
    for (int k = 0; k < args.turntable; ++k) turns.push_back(2.0f * pi * float(k) / float(views));

    BvhOptions bvh_options;
    bvh_options.threads = args.threads;  // --threads bounds the build too.
    bvh_options.split_budget = args.split_budget;
    SceneBvh bvh(bvh_options, args.bvh_update);
    ImageAttributes settings;

    Tonemap curve = Tonemap::neutral;
    parse_tonemap(args.tonemap, curve);
    const DisplaySettings display{args.exposure, curve, args.transparent};
    const ImageJob job{args, options, display, size, interrupt, stages};
    // The environment is made again only when what it depends on changes: the studio turns
    // with the camera's yaw; a map or the sky stays where the user put it, read once however
    // many frames and views there are. (Copies share the map.)
    const bool follows_camera = args.environment.kind == EnvironmentArgs::Kind::scene_default;
    std::optional<Environment> environment_made;
    float environment_yaw = 0.0f;
    auto environment_for = [&](const CameraSpec& spec) {
        const float yaw = follows_camera ? camera_yaw_degrees(spec) : 0.0f;
        if (!environment_made || yaw != environment_yaw) {
            environment_made = make_environment(args.environment, yaw);
            environment_yaw = yaw;
        }
        return *environment_made;
    };
    std::size_t replaced = 0;  // Mesh instances placed again, over the frames after the first.
    // A file without cameras, animated: the view that frames the whole animation.
    std::optional<CameraSpec> steady_view;
    if (times.front() && scene.cameras.empty() && args.camera == "0" && !args.turntable) {
        stages.start("pose");
        steady_view = animation_view(animated, *times.front(), float(size.x) / float(size.y));
        warned = print_warnings(scene, warned);
    }
    // One pose: the file's buffers and decoded meshes need not stay beside the BVH (they raised
    // MetalRoughSpheres' peak from 304 to 329 MiB).
    if (times.size() == 1) animated.forget_poses();
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (i > 0) {
            stages.start("pose");
            animated.pose(*times[i]);
            replaced += animated.instances_placed();
            warned = print_warnings(scene, warned);
        }
        // Cameras follow their animated nodes; the automatic view frames the scene (an
        // animated one: all of its poses, steady_view).
        const CameraSpec* scene_camera =
            scene.cameras.empty() ? nullptr : &select_camera(scene, args.camera);
        const CameraSpec view = steady_view ? *steady_view
                                            : choose_view(args, scene, scene_camera,
                                                          float(size.x) / float(size.y), turns);
        // Before the BVH build, so that an unreadable map fails fast.
        stages.start("environment");
        const Environment first_environment = environment_for(view);
        // Recorded before rendering, so the scene's identity is that of the file just loaded,
        // and after the environment, whose map's identity it records and which says first
        // that a map cannot be read.
        if (i == 0) settings = render_settings(args, size.x, size.y);
        stages.start("bvh");
        const Tracer tracer(scene, bvh.update(scene));
        for (auto& [name, value] : settings)
            if (name == "glint:anim_time") value = anim_time_attribute(args, times[i]);
        for (int k = 0; k < views; ++k) {
            const CameraSpec spec = args.turntable ? orbit_camera(view, scene, turns[k]) : view;
            stages.start("environment");
            const Environment environment = k > 0 ? environment_for(spec) : first_environment;
            FrameInfo frame{options.region.x0, options.region.y0, size.x, size.y, settings};
            if (args.turntable)
                frame.attributes.emplace_back("glint:turntable_frame", std::to_string(k));
            const std::filesystem::path output =
                args.turntable ? frame_file(args.output, k, views)
                : args.frames  ? frame_file(args.output, args.frames->first + int(i), 1)
                               : args.output;
            if (auto code = render_image(job, tracer, environment, spec, frame, output))
                return *code;
        }
        if (args.frames && !args.quiet) {
            const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
            const std::size_t done = i + 1, left = times.size() - done;
            std::fprintf(stderr, "glint: frame %d done (%zu of %zu), %.1f s, ETA %.1f s\n",
                         args.frames->first + int(i), done, times.size(), elapsed,
                         elapsed / double(done) * double(left));
        }
    }
    if (args.frames && !args.quiet)
        std::printf(
            "sequence: %zu frames, BVH built %s and refitted %s, %.1f of %zu mesh instances "
            "placed again per frame\n",
            times.size(), times_text(bvh.builds()).c_str(), times_text(bvh.refits()).c_str(),
            times.size() > 1 ? double(replaced) / double(times.size() - 1) : 0.0,
            scene.stats.instances);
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
        if (render.count("--animation") && !r.anim_time && !r.frames)
            throw CLI::ValidationError("--animation", "requires --anim-time or --frames");
        if (r.batch && r.frames)
            throw CLI::ValidationError("--frames", "renders one scene, not a batch");
        if (r.frames && r.output.filename().string().find('#') == std::string::npos)
            throw CLI::ValidationError(
                "-o", "--frames needs a run of # in the output name for the frame number (e.g. " +
                          r.output.stem().string() + "_####" + r.output.extension().string() + ")");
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
