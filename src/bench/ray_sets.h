#pragma once

#include <cstdint>
#include <vector>

#include "accel/accelerator.h"
#include "render/camera.h"
#include "scene/scene.h"

namespace glint {

/// The three ray workloads of `glint bench`, generated once with a fixed seed so that every
/// kernel traces exactly the same rays.
struct RaySets {
    std::vector<Ray> primary;  ///< One jittered camera ray per pixel (coherent).
    std::vector<Ray> diffuse;  ///< From every primary hit, one cosine-distributed bounce.
    std::vector<Ray> shadow;   ///< From every primary hit to a light (or a point above the scene).
};

/// Makes the ray sets for a width x height view; `accel` finds the primary hits.
RaySets make_ray_sets(const Scene& scene, const Accelerator& accel, const Camera& camera, int width,
                      int height, uint64_t seed);

}  // namespace glint
