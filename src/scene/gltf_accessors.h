#pragma once

// Internal to the glTF loader: typed, bounds-checked reads of accessors.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "scene/gltf_context.h"

namespace glint::gltf {

/// Reads accessor `index` as `count x components` floats, honouring byteOffset, byteStride,
/// normalised integers and sparse substitution. The accessor must have `components` components
/// (or, when `alt_components` > 0, that many instead, e.g. VEC3 or VEC4 colours); returns the
/// component count read through `components_read`. Throws on anything out of bounds.
std::vector<float> read_floats(const Context& ctx, int index, int components,
                               int alt_components = 0, int* components_read = nullptr);

/// Throws "<who>: NAME has COUNT values but POSITION has VERTICES" unless they agree.
inline void check_vertex_count(const Context& ctx, std::size_t count, std::size_t vertices,
                               const std::string& who, const std::string& name) {
    if (count != vertices)
        ctx.fail(who + ": " + name + " has " + std::to_string(count) + " values but POSITION has " +
                 std::to_string(vertices));
}

/// The bytes [offset, offset + length) of buffer view `index`, all checked to lie in its buffer
/// (an error naming `who` otherwise).
const unsigned char* view_bytes(const Context& ctx, int index, uint64_t offset, uint64_t length,
                                const std::string& who);

/// All of buffer view `index`'s bytes, checked as view_bytes() checks them.
std::span<const unsigned char> whole_view(const Context& ctx, int index, const std::string& who);

/// Reads an index accessor (unsigned byte, short or int scalars).
std::vector<uint32_t> read_indices(const Context& ctx, int index);

}  // namespace glint::gltf
