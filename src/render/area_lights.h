#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "scene/scene.h"

namespace glint {

/// A point chosen on an emissive triangle.
struct AreaLightSample {
    glm::vec3 position;
    glm::vec3 position_error;
    glm::vec3 normal;  ///< Unit, on the emitting (front) side.
    float u, v;        ///< Barycentrics of corners 1 and 2, for evaluating the emission.
    uint32_t prim;
    float pdf_area;  ///< Probability density per unit area.
};

/// Every emissive triangle of a scene as an area light, chosen in proportion to its power
/// (area x emitted luminance) through a cumulative table: O(log n) per sample, so 10^5 emissive
/// triangles cost little more than one.
class AreaLights {
  public:
    explicit AreaLights(const Scene& scene);

    bool empty() const { return prims_.empty(); }
    std::size_t size() const { return prims_.size(); }

    /// A point on a light, from two uniform numbers for the triangle choice and the point.
    AreaLightSample sample(float u_pick, glm::vec2 u_point) const;

    /// Area density with which sample() produces a point on triangle `prim` (0 if not a light).
    float pdf_area(uint32_t prim) const;

  private:
    const Scene& scene_;
    std::vector<uint32_t> prims_;     ///< Light index -> triangle.
    std::vector<float> cdf_;          ///< Normalised running sum of power, cdf_.back() == 1.
    std::vector<float> pdf_by_prim_;  ///< Triangle -> choice probability / area (0: not a light).
};

}  // namespace glint
