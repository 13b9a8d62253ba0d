#pragma once

// Internal to the glTF loader: reading the JSON values tinygltf leaves unparsed (extensions),
// with a fallback for whatever is missing or of the wrong type.

#include <tiny_gltf.h>
#include <cmath>
#include <limits>

namespace glint::gltf {

/// obj[key], or a null value when obj is not an object or has no such key (tinygltf's Get
/// asserts on non-objects).
inline const tinygltf::Value& member(const tinygltf::Value& obj, const char* key) {
    static const tinygltf::Value null;
    return obj.Has(key) ? obj.Get(key) : null;
}

/// A JSON number as float, or `fallback` when the value is missing or not a number.
inline float number_or(const tinygltf::Value& v, float fallback) {
    return v.IsNumber() ? float(v.GetNumberAsDouble()) : fallback;
}

/// A JSON number as int, saturated to the int range (a cast of 1e10 would be undefined), or
/// `fallback` when the value is missing or not a number.
inline int int_or(const tinygltf::Value& v, int fallback) {
    if (!v.IsNumber()) return fallback;
    const double d = std::floor(v.GetNumberAsDouble());
    if (!(d > double(std::numeric_limits<int>::min()))) return std::numeric_limits<int>::min();
    if (!(d < double(std::numeric_limits<int>::max()))) return std::numeric_limits<int>::max();
    return int(d);
}

}  // namespace glint::gltf
