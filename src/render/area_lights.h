#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "accel/accelerator.h"
#include "scene/scene.h"

namespace glint {

/// A point chosen on an emissive triangle.
struct AreaLightSample {
    glm::vec3 position;
    glm::vec3 position_error;
    glm::vec3 normal;  ///< Unit, on the emitting (front) side.
    /// The point as a hit on the triangle (t unset), for evaluating the emission there.
    Hit hit;
    float pdf_area;  ///< Probability density per unit area.
};

/// Every emissive triangle of a scene as an area light, each instance's copies included,
/// chosen in proportion to its power (area x emitted luminance) through a cumulative table:
/// O(log n) per sample, so 10^5 emissive triangles cost little more than one.
class AreaLights {
  public:
    explicit AreaLights(const Scene& scene);

    bool empty() const { return lights_.empty(); }
    std::size_t size() const { return lights_.size(); }

    /// A point on a light, from two uniform numbers for the triangle choice and the point.
    AreaLightSample sample(float u_pick, glm::vec2 u_point) const;

    /// Area density with which sample() produces the point of `hit` (0 if not on a light).
    float pdf_area(const Hit& hit) const;

    /// Bytes the lights of `scene` take: for reusing an instanced emissive mesh, one light per
    /// copy.
    static std::size_t bytes_for(const Scene& scene);

  private:
    /// An emissive triangle in world space, counter-clockwise around its front.
    struct Emitter {
        Triangle corners;
        glm::vec3 normal;  ///< Unit, on the front.
        float pdf_area;    ///< pdf_area() of its points, the same all over it.
        uint32_t prim, instance;
        bool mirrored;  ///< corners 1 and 2 are the triangle's corners 2 and 1.
    };

    const Scene& scene_;
    std::vector<Emitter> lights_;
    std::vector<float> cdf_;  ///< Normalised running sum of power, cdf_.back() == 1.
    /// 1 / the total power: a light triangle is chosen with probability power / total, so its
    /// points have density (area x luminance / total) / area = luminance / total.
    double inverse_total_ = 0.0;
};

}  // namespace glint
