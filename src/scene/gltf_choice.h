#pragma once

// Internal to the glTF loader: picking one of the file's numbered, optionally named items (an
// animation, a material variant) from a command line's "NAME or INDEX".

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace glint::gltf {

/// "<kind> N 'name'" (the name only when there is one), as messages name an item.
inline std::string item_name(const std::string& kind, std::size_t index, const std::string& name) {
    return kind + " " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

/// The item `wanted` picks: all digits is an index, anything else a name (the first with it).
inline std::optional<std::size_t> pick(const std::vector<std::string>& names,
                                       const std::string& wanted) {
    const bool is_index = !wanted.empty() && std::all_of(wanted.begin(), wanted.end(), [](char c) {
        return c >= '0' && c <= '9';
    });
    for (std::size_t i = 0; i < names.size(); ++i)
        if (is_index ? wanted == std::to_string(i) : names[i] == wanted) return i;
    return std::nullopt;
}

/// "<kind> 'wanted' does not exist (the file has <kind> 0 'a', <kind> 1)", or "(the file has no
/// <kind>s)": what an unknown choice is told.
inline std::string no_such_item(const std::string& kind, const std::string& wanted,
                                const std::vector<std::string>& names) {
    std::string known;
    for (std::size_t i = 0; i < names.size(); ++i)
        known += (i ? ", " : "") + item_name(kind, i, names[i]);
    return kind + " '" + wanted + "' does not exist (" +
           (known.empty() ? "the file has no " + kind + "s" : "the file has " + known) + ")";
}

}  // namespace glint::gltf
