#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "geometry/ray.h"
#include "render/sampler.h"

namespace glint {

/// One camera sample's estimate and its first-hit AOVs.
struct SampleResult {
    glm::vec3 radiance{0.0f};
    bool hit = false;
    float depth = 0.0f;  ///< Distance to the first hit; +inf when the ray escapes.
    glm::vec3 normal{0.0f};
    glm::vec3 albedo{0.0f};
    glm::vec3 position{0.0f};  ///< World position of the first hit.
    uint32_t rays = 0;         ///< Rays traced for this sample, for the Mrays/s figure.
};

/// A light-transport algorithm: turns a camera ray into a radiance estimate. The renderer calls
/// it from many threads at once, so li() must not modify the integrator.
class Integrator {
  public:
    virtual ~Integrator() = default;
    virtual SampleResult li(const Ray& ray, Sampler& sampler) const = 0;
    /// The first-hit AOVs (hit, depth, normal, position) of a ray through a pixel's centre; its
    /// radiance is not used. By default a whole sample: an integrator whose samples are costly
    /// stops at the first hit instead.
    virtual SampleResult first_hit(const Ray& ray, Sampler& sampler) const {
        return li(ray, sampler);
    }
};

}  // namespace glint
