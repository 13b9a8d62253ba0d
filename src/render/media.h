#pragma once

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <glm/exponential.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace glint {

/// KHR_materials_volume's absorption as Beer-Lambert coefficients per world unit:
/// sigma = -ln(attenuationColor) / attenuationDistance, so that white light turns into
/// attenuationColor after attenuationDistance. Zero without a distance (no absorption); a black
/// channel absorbs everything it can (its colour is clamped to the smallest normal float).
inline glm::vec3 absorption_coefficients(const Material& m) {
    if (!(m.attenuation_distance > 0.0f) || !std::isfinite(m.attenuation_distance))
        return glm::vec3(0.0f);
    const glm::vec3 c = glm::clamp(m.attenuation_color, FLT_MIN, 1.0f);
    return -glm::log(c) / m.attenuation_distance;
}

/// The fraction of light left after `distance` (> 0, may be infinite) through a medium that
/// absorbs `sigma` per unit length.
inline glm::vec3 beer_lambert(const glm::vec3& sigma, float distance) {
    if (sigma == glm::vec3(0.0f)) return glm::vec3(1.0f);
    glm::vec3 t;
    for (int k = 0; k < 3; ++k) t[k] = sigma[k] > 0.0f ? std::exp(-sigma[k] * distance) : 1.0f;
    return t;
}

/// The volumes a path is inside, innermost last: the materials whose closed meshes it entered
/// through a front face and has not yet left through a back face. Nested volumes (water in a
/// glass) follow the enclosing-volume rule: the innermost one is the medium the path is in, and
/// each crossing refracts by the ratio of the indices of refraction on its two sides. A fixed
/// capacity keeps paths free of heap allocation; a path nested deeper forgets the outermost.
class MediumStack {
  public:
    static constexpr int capacity = 4;

    /// The innermost medium's index of refraction (1: air) and absorption.
    float ior() const { return size_ > 0 ? entries_[size_ - 1].ior : 1.0f; }
    const glm::vec3& absorption() const {
        static constexpr glm::vec3 none(0.0f);
        return size_ > 0 ? entries_[size_ - 1].sigma : none;
    }
    bool empty() const { return size_ == 0; }

    /// The stack after crossing the surface of volume `material` (m, of index `ior` at the
    /// path's wavelength): entering through the front face, leaving through the back. Leaving a
    /// volume the path was never in (the camera inside it, or an open mesh) leaves the stack as
    /// it is, with the path taken to have been in m.
    MediumStack crossed(uint32_t material, const Material& m, float ior, bool front_face) const {
        MediumStack next = *this;
        if (front_face) {
            if (next.size_ == capacity) {
                std::copy(next.entries_.begin() + 1, next.entries_.end(), next.entries_.begin());
                --next.size_;
            }
            next.entries_[next.size_++] = Entry{material, ior, absorption_coefficients(m)};
            return next;
        }
        for (int i = next.size_ - 1; i >= 0; --i) {
            if (next.entries_[i].material != material) continue;
            std::copy(next.entries_.begin() + i + 1, next.entries_.begin() + next.size_,
                      next.entries_.begin() + i);
            --next.size_;
            break;
        }
        return next;
    }

    /// The relative index of refraction of that crossing, into or out of a volume of index
    /// `ior`: the index after it over the index before it (ShadingParams::relative_ior).
    float relative_ior(const MediumStack& after, float ior, bool front_face) const {
        const bool tracked = front_face || after.size_ < size_;
        return after.ior() / (tracked ? this->ior() : ior);
    }

  private:
    struct Entry {
        uint32_t material;
        float ior;
        glm::vec3 sigma;
    };
    std::array<Entry, capacity> entries_{};
    int size_ = 0;
};

}  // namespace glint
