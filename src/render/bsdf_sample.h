#pragma once

#include <glm/vec3.hpp>

namespace glint {

/// A direction drawn from a BSDF.
struct BsdfSample {
    glm::vec3 wi;      ///< Unit, world space.
    glm::vec3 weight;  ///< f |cos theta_i| / pdf: what the path throughput is multiplied by.
    float pdf;         ///< Solid-angle density; for a delta lobe, the probability of choosing it.
    bool delta;        ///< From a perfectly smooth lobe: light sampling could not have found it.
    /// Straight through a smooth thin wall (wi = -wo): shadow rays see through such walls
    /// (Bsdf::straight_through()), so light sampling at the vertex before it could.
    bool straight = false;
};

}  // namespace glint
