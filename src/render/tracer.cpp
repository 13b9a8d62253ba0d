#include "render/tracer.h"

#include <algorithm>
#include <cmath>

#include "render/material_eval.h"
#include "render/surface.h"

namespace glint {

Tracer::Tracer(const Scene& scene, const Accelerator& accel)
    : scene_(scene),
      accel_(accel),
      has_masks_(std::any_of(scene.materials.begin(), scene.materials.end(),
                             [](const Material& m) { return m.alpha_mode == AlphaMode::mask; })) {}

std::optional<Hit> Tracer::closest(Ray ray) const {
    // Each masked hit moves t_min just past it; a ray meets only finitely many triangles.
    for (;;) {
        std::optional<Hit> hit = accel_.intersect(ray);
        if (!hit || !has_masks_ || !alpha_masked(scene_, surface_at(scene_, ray, *hit))) return hit;
        ray.t_min = std::nextafter(hit->t, std::numeric_limits<float>::infinity());
    }
}

bool Tracer::occluded(const Ray& ray) const {
    if (!has_masks_) return accel_.occluded(ray);
    return closest(ray).has_value();
}

}  // namespace glint
