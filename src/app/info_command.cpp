#include <cstdio>

#include "app/commands.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

const char* light_type(LightType t) {
    switch (t) {
        case LightType::point:
            return "point";
        case LightType::spot:
            return "spot";
        default:
            return "directional";
    }
}

}  // namespace

int run_info(const InfoArgs& args) {
    const Scene scene = load_gltf(args.scene, {args.scene_index});
    const SceneStats& s = scene.stats;
    std::printf("%s\n", scene.source.c_str());
    std::printf("  nodes       %zu\n", s.nodes);
    std::printf("  meshes      %zu (%zu primitives, %zu instances)\n", s.meshes, s.primitives,
                s.instances);
    std::printf("  triangles   %zu\n", scene.triangles.size());
    std::printf("  vertices    %zu\n", scene.positions.size());
    std::printf("  materials   %zu\n", scene.materials.size() - 1);
    std::printf("  textures    %zu (%zu images decoded)\n", scene.textures.size(),
                scene.images.size());
    std::printf("  cameras     %zu\n", scene.cameras.size());
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        const CameraSpec& c = scene.cameras[i];
        if (c.projection == Projection::perspective)
            std::printf(
                "    %zu: '%s' perspective, yfov %.4f rad%s\n", i, c.name.c_str(), c.yfov,
                c.aspect_ratio > 0 ? (", aspect " + std::to_string(c.aspect_ratio)).c_str() : "");
        else
            std::printf("    %zu: '%s' orthographic, xmag %g, ymag %g\n", i, c.name.c_str(), c.xmag,
                        c.ymag);
    }
    std::printf("  lights      %zu\n", scene.lights.size());
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        std::printf("    %zu: '%s' %s, intensity %g\n", i, l.name.c_str(), light_type(l.type),
                    l.intensity);
    }
    if (scene.bounds.empty()) {
        std::printf("  bounds      (empty)\n");
    } else {
        const auto& b = scene.bounds;
        std::printf("  bounds      (%g, %g, %g) - (%g, %g, %g)\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x,
                    b.hi.y, b.hi.z);
    }
    std::printf("  skipped     %zu\n", scene.warnings.size());
    for (const std::string& w : scene.warnings) std::printf("    %s\n", w.c_str());
    return 0;
}

}  // namespace glint
