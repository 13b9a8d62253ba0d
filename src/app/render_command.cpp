#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "accel/wide_bvh.h"
#include "app/commands.h"
#include "app/environment_setup.h"
#include "app/interrupt_watcher.h"
#include "app/progress_display.h"
#include "app/resources.h"
#include "base/error.h"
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
void check_memory(const Scene& scene, int width, int height) {
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    // Film, plus the float copy (11 channels) and OpenImageIO's buffer made when writing.
    const std::size_t image = pixels * (sizeof(FilmPixel) + 2 * 11 * sizeof(float));
    const std::size_t needed = WideBvh::estimated_build_bytes(scene.triangles.size()) +
                               scene.triangles.size() * sizeof(Triangle) + image;
    const std::size_t available = available_memory();
    if (available && needed > available)
        throw Error(scene.source + ": rendering " + std::to_string(width) + "x" +
                    std::to_string(height) + " needs about " + gib(needed) + " but only " +
                    gib(available) + " of memory is available");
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
    if (name == "path") return std::make_unique<PathTracer>(tracer, environment, max_depth, cone);
    if (name == "direct") return std::make_unique<DirectIntegrator>(tracer, environment, cone);
    const DebugView view = name == "ao"        ? DebugView::ao
                           : name == "normals" ? DebugView::normals
                           : name == "albedo"  ? DebugView::albedo
                                               : DebugView::depth;
    return std::make_unique<DebugIntegrator>(tracer, view, cone);
}

}  // namespace

int run_render(const RenderArgs& args) {
    const InterruptWatcher interrupt;  // First, so every later thread inherits its signal mask.
    const Scene scene = load_gltf(args.scene, {args.scene_index});
    for (const std::string& w : scene.warnings) std::cerr << "glint: warning: " << w << '\n';

    const CameraSpec* scene_camera =
        scene.cameras.empty() ? nullptr : &select_camera(scene, args.camera);
    const glm::ivec2 size =
        args.width > 0 ? glm::ivec2(args.width, args.height) : default_resolution(scene_camera);
    check_memory(scene, size.x, size.y);
    const Camera camera(
        camera_or_framing(scene, scene_camera, args.camera, float(size.x) / float(size.y)), size.x,
        size.y);

    // Before the BVH build, so that an unreadable map fails fast.
    const Environment environment = make_environment(args.environment, scene, args.quiet);
    const WideBvh bvh(scene_triangles(scene));
    const Tracer tracer(scene, bvh);
    const std::unique_ptr<Integrator> integrator =
        make_integrator(args.integrator, tracer, environment, args.max_depth, camera.pixel_cone());

    RenderOptions options;
    options.width = size.x;
    options.height = size.y;
    options.spp = args.spp;
    options.seed = args.seed;
    options.threads = args.threads;
    ProgressDisplay progress(!args.quiet && isatty(STDERR_FILENO));
    RenderStats stats;
    const Film film = render(
        camera, *integrator, options, &stats, [&](double f) { progress.update(f); },
        interrupt.token());
    progress.finish();

    Tonemap curve = Tonemap::neutral;
    parse_tonemap(args.tonemap, curve);
    if (!stats.complete) {
        const int sig = interrupt.signal();
        if (args.save_partial) write_image(film, args.output, {args.exposure, curve});
        std::cerr << "glint: interrupted by " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << "; "
                  << (args.save_partial ? "partial image written to " + args.output.string()
                                        : std::string("no image written"))
                  << '\n';
        return 128 + sig;
    }
    write_image(film, args.output, {args.exposure, curve});

    if (!args.quiet) {
        std::printf("%s: %dx%d, %d spp, %zu triangles, %.2f s, %.2f Mrays/s, peak memory %zu MiB\n",
                    args.output.string().c_str(), size.x, size.y, args.spp, scene.triangles.size(),
                    stats.seconds, double(stats.rays) / stats.seconds * 1e-6, peak_memory() >> 20);
        if (stats.dropped_samples)
            std::printf("%llu samples were NaN or infinite and were dropped\n",
                        (unsigned long long)stats.dropped_samples);
    }
    return 0;
}

}  // namespace glint
