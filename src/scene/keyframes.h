#pragma once

// glTF animation sampling (glTF 3.11), on plain numbers: no glTF types, so it is testable alone.

#include <cstddef>
#include <vector>

namespace glint {

enum class Interpolation { linear, step, cubic_spline };

/// One sampler's keys: `times` strictly increasing and finite; per key `width` values (3 for a
/// translation or scale, 4 for a quaternion x, y, z, w, the morph target count for weights), or
/// for cubic_spline three groups of `width` per key: in-tangent, value, out-tangent.
struct Keyframes {
    std::vector<float> times;
    std::vector<float> values;
    std::size_t width = 0;
    Interpolation interpolation = Interpolation::linear;
    bool quaternion = false;  ///< Rotations: shortest-path slerp, unit length after the spline.
};

/// The value at time `t`, clamped to the first key before it and the last key after it. At a
/// key's time exactly, that key's value as stored.
std::vector<double> sample(const Keyframes& keys, double t);

}  // namespace glint
