#include "bench/ray_sets.h"

#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "render/rng.h"
#include "render/sampling.h"
#include "render/surface.h"

namespace glint {
namespace {

/// A shadow ray from a surface point towards the i-th primary hit's light.
Ray shadow_ray(const Scene& scene, const SurfacePoint& s, const glm::vec3& ng, uint32_t i) {
    glm::vec3 target =
        scene.bounds.centre() + glm::vec3(0, glm::length(scene.bounds.diagonal()), 0);
    bool infinite = false;
    glm::vec3 dir_to_light{0.0f};
    if (!scene.lights.empty()) {
        const Light& light = scene.lights[mix64(i) % scene.lights.size()];
        if (light.type == LightType::directional) {
            infinite = true;
            dir_to_light = -light.direction;
        } else {
            target = light.position;
        }
    }
    Ray ray;
    if (infinite) {
        ray.origin = offset_ray_origin(s.position, s.position_error, ng, dir_to_light);
        ray.dir = dir_to_light;
    } else {
        const glm::vec3 to = target - s.position;
        ray.origin = offset_ray_origin(s.position, s.position_error, ng, to);
        const float d = glm::length(target - ray.origin);
        ray.dir = (target - ray.origin) / d;
        ray.t_max = d;
    }
    return ray;
}

}  // namespace

RaySets make_ray_sets(const Scene& scene, const Accelerator& accel, const Camera& camera, int width,
                      int height, uint64_t seed) {
    RaySets sets;
    sets.primary.reserve(std::size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            Rng rng(seed, uint32_t(x), uint32_t(y), 0);
            const float jx = rng.next_float(), jy = rng.next_float();
            sets.primary.push_back(camera.generate_ray({float(x) + jx, float(y) + jy}));
        }
    for (uint32_t i = 0; i < sets.primary.size(); ++i) {
        const Ray& ray = sets.primary[i];
        const std::optional<Hit> hit = accel.intersect(ray);
        if (!hit) continue;
        const SurfacePoint s = surface_at(scene, ray, *hit);
        const glm::vec3 ng = s.front_face ? s.geometric_normal : -s.geometric_normal;
        Rng rng(seed, i, 0, 1);
        Ray bounce;
        bounce.origin = offset_ray_origin(s.position, s.position_error, ng, ng);
        bounce.dir =
            Frame(ng).to_world(sample_cosine_hemisphere({rng.next_float(), rng.next_float()}));
        sets.diffuse.push_back(leaving(bounce, *hit));
        sets.shadow.push_back(leaving(shadow_ray(scene, s, ng, i), *hit));
    }
    return sets;
}

}  // namespace glint
