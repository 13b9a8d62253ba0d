#include "render/tracer.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "render/material_eval.h"
#include "render/surface.h"

namespace glint {

Tracer::Tracer(const Scene& scene, const Accelerator& accel)
    : scene_(scene),
      accel_(accel),
      has_masks_(std::any_of(scene.materials.begin(), scene.materials.end(),
                             [](const Material& m) { return m.alpha_mode == AlphaMode::mask; })) {}

/// Whether the hit is on the back of a triangle whose material is single-sided.
bool culled_back_face(const Scene& scene, const Ray& ray, const Hit& hit) {
    if (scene.materials[scene.triangle_materials[hit.prim]].double_sided) return false;
    const Triangle t = scene.triangle(hit.prim);
    return glm::dot(ray.dir, glm::cross(t.p1 - t.p0, t.p2 - t.p0)) > 0.0f;
}

std::optional<Hit> Tracer::closest(Ray ray, bool cull_back_faces) const {
    // Each skipped hit moves t_min just past it; a ray meets only finitely many triangles.
    for (;;) {
        std::optional<Hit> hit = accel_.intersect(ray);
        if (!hit) return hit;
        const bool skip = (cull_back_faces && culled_back_face(scene_, ray, *hit)) ||
                          (has_masks_ && alpha_masked(scene_, surface_at(scene_, ray, *hit)));
        if (!skip) return hit;
        ray.t_min = std::nextafter(hit->t, std::numeric_limits<float>::infinity());
    }
}

bool Tracer::occluded(const Ray& ray) const {
    if (!has_masks_) return accel_.occluded(ray);
    return closest(ray).has_value();
}

}  // namespace glint
