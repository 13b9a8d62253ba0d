#include "scene/scene.h"

namespace glint {

std::vector<Triangle> scene_triangles(const Scene& scene) {
    std::vector<Triangle> out(scene.triangles.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = scene.triangle(i);
    return out;
}

}  // namespace glint
