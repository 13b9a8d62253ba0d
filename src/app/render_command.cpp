#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "accel/bvh.h"
#include "app/commands.h"
#include "app/progress_display.h"
#include "base/error.h"
#include "image/image_io.h"
#include "render/direct_integrator.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace glint {

int run_render(const RenderArgs& args) {
    const Scene scene = load_gltf(args.scene, {args.scene_index});
    for (const std::string& w : scene.warnings) std::cerr << "glint: warning: " << w << '\n';

    // The camera: the selected scene camera, or one that frames the scene.
    const bool has_camera = !scene.cameras.empty();
    if (!has_camera && args.camera != "0")
        throw Error(scene.source + ": no camera '" + args.camera + "' (the scene has no cameras)");
    const CameraSpec* chosen = has_camera ? &select_camera(scene, args.camera) : nullptr;
    RenderOptions options;
    const glm::ivec2 size =
        args.width > 0 ? glm::ivec2(args.width, args.height) : default_resolution(chosen);
    options.width = size.x;
    options.height = size.y;
    options.spp = args.spp;
    options.seed = args.seed;
    options.threads = args.threads;
    const CameraSpec spec =
        has_camera ? *chosen : framing_camera(scene.bounds, float(size.x) / float(size.y));
    const Camera camera(spec, size.x, size.y);

    const Bvh bvh(scene_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Environment environment = default_environment(scene);
    if (scene.lights.empty()) {
        if (!args.quiet)
            std::cerr << "glint: " << scene.source
                      << " has no punctual lights; lighting it with a uniform white environment\n";
    }
    const DirectIntegrator integrator(tracer, environment);

    ProgressDisplay progress(!args.quiet && isatty(STDERR_FILENO));
    RenderStats stats;
    const Film film = render(camera, integrator, options, &stats,
                             [&](double fraction) { progress.update(fraction); });
    progress.finish();

    Tonemap curve = Tonemap::neutral;
    parse_tonemap(args.tonemap, curve);
    write_image(film, args.output, {args.exposure, curve});

    if (!args.quiet) {
        std::printf("%s: %dx%d, %d spp, %zu triangles, %.2f s, %.2f Mrays/s\n",
                    args.output.string().c_str(), size.x, size.y, args.spp, scene.triangles.size(),
                    stats.seconds, double(stats.rays) / stats.seconds * 1e-6);
        if (stats.dropped_samples)
            std::printf("%llu samples were NaN or infinite and were dropped\n",
                        (unsigned long long)stats.dropped_samples);
    }
    return 0;
}

}  // namespace glint
