#include "render/tracer.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "render/material_eval.h"
#include "render/surface.h"

namespace glint {

Tracer::Tracer(const Scene& scene, const Accelerator& accel)
    : scene_(scene),
      accel_(accel),
      has_masks_(std::any_of(scene.materials.begin(), scene.materials.end(),
                             [](const Material& m) { return m.alpha_mode == AlphaMode::mask; })),
      has_blends_(std::any_of(scene.materials.begin(), scene.materials.end(),
                              [](const Material& m) { return m.alpha_mode == AlphaMode::blend; })) {
}

namespace {

/// Whether the hit is on the back of a triangle whose material is single-sided and not blended.
bool culled_back_face(const Scene& scene, const Ray& ray, const Hit& hit) {
    // A blended surface is seen through: behind its front lies its own far side (a blended
    // glass shell shows both walls, as in Cycles and Mitsuba), which a rasterizer culls only
    // because it cannot sort blended faces.
    const Material& m = scene.materials[hit_material(scene, hit)];
    if (m.double_sided || m.alpha_mode == AlphaMode::blend) return false;
    const Triangle t = hit_triangle(scene, hit);
    return glm::dot(ray.dir, glm::cross(t.p1 - t.p0, t.p2 - t.p0)) > 0.0f;
}

/// Whether a hit on an alpha-blended surface lets this ray through: with probability 1 - alpha.
bool passes_blend(const Scene& scene, const Ray& ray, const Hit& hit, Rng& rng) {
    if (scene.materials[hit_material(scene, hit)].alpha_mode != AlphaMode::blend) return false;
    return rng.next_float() >= base_color(scene, surface_at(scene, ray, hit)).a;
}

}  // namespace

std::optional<Hit> Tracer::closest(Ray ray, bool cull_back_faces, Rng* rng) const {
    // Each skipped hit moves t_min just past it; a ray meets only finitely many triangles.
    for (;;) {
        std::optional<Hit> hit = accel_.intersect(ray);
        if (!hit) return hit;
        const bool skip = (cull_back_faces && culled_back_face(scene_, ray, *hit)) ||
                          (has_masks_ && alpha_masked(scene_, surface_at(scene_, ray, *hit))) ||
                          (has_blends_ && rng && passes_blend(scene_, ray, *hit, *rng));
        if (!skip) return hit;
        // From t_min when the hit lies before it: Embree's t, a reciprocal times a distance,
        // can come out an ulp short of a t_min its scaled test accepted, and moving on from
        // that t would find the same hit forever.
        ray.t_min = next_float_up(std::max(hit->t, ray.t_min));
    }
}

bool Tracer::occluded(const Ray& ray, Rng* rng) const {
    if (!has_masks_ && !(has_blends_ && rng)) return accel_.occluded(ray);
    return closest(ray, false, rng).has_value();
}

}  // namespace glint
