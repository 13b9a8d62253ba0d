#pragma once

#include <glm/vec3.hpp>

#include "render/rng.h"
#include "render/tracer.h"

namespace glint {

/// Shadow rays as light sampling needs them: what fraction of light gets from one end of a
/// segment to the other. Opaque surfaces stop it; smooth thin walls (KHR_materials_transmission
/// without a volume, roughness 0) let through what their straight-on delta lobe does, so that a
/// room behind a window is lit by next-event estimation rather than only by the rare BSDF
/// samples that find the sky through the glass. A rough or refracting surface stops a shadow
/// ray: light through it can only be found by BSDF sampling.
class ShadowRays {
  public:
    explicit ShadowRays(const Tracer& tracer);

    /// The light a segment lets through, per channel: 0 or 1 in scenes without thin walls (one
    /// any-hit query), else the product of the walls' transmittances. `ray` is the segment:
    /// origin, direction of any length, t in [t_min, t_max].
    glm::vec3 transmittance(const Ray& ray, Rng* rng) const {
        glm::vec3 through(1.0f);
        return visible(ray, rng, through) ? through : glm::vec3(0.0f);
    }
    /// The same as a test: whether any light gets through, and if so, `through` multiplied by
    /// how much (left as it is in scenes without thin walls, the common case).
    bool visible(const Ray& ray, Rng* rng, glm::vec3& through) const {
        if (!see_through_) return !tracer_.occluded(ray, rng);
        through *= through_walls(ray, rng);
        return through != glm::vec3(0.0f);
    }

  private:
    glm::vec3 through_walls(Ray ray, Rng* rng) const;

    const Tracer& tracer_;
    bool see_through_;  ///< The scene has thin transmissive materials.
};

}  // namespace glint
