#pragma once

// Internal to the glTF loader: reading the JSON values tinygltf leaves unparsed (extensions),
// with a fallback for whatever is missing or of the wrong type.

#include <tiny_gltf.h>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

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

/// The index a JSON number names when it is a whole number in [0, count), else nullopt (also
/// for no number at all). Checked as a double: tinygltf's GetNumberAsInt() casts a real such as
/// 1e10 straight to int, which is undefined behaviour.
inline std::optional<std::size_t> index_below(const tinygltf::Value& v, double count) {
    if (!v.IsNumber()) return std::nullopt;
    const double d = v.GetNumberAsDouble();
    if (!(d >= 0.0 && d < count && d == std::floor(d))) return std::nullopt;
    return std::size_t(d);
}

}  // namespace glint::gltf
