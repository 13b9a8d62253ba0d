#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace glint {

/// A precomputed table that glint ships in its source (src/render/baked/), as shipped or as the
/// code that derives it computes it now: what `glint-bake-tables` writes and what a test holds
/// the shipped tables to. Each table is read at lookup time straight from its constant data, so
/// no render waits while one is integrated.
struct BakedTable {
    std::string file;                ///< Its file in src/render/baked/.
    std::vector<float> values;       ///< Flat, in the order of its initializer.
    std::vector<std::size_t> parts;  ///< The lengths of its initializer's members, in order.
};

/// Every baked table (recompute = false: as shipped; true: computed now, which takes about
/// 0.3 s).
std::vector<BakedTable> baked_tables(bool recompute);

/// The text of a table's file: its members' values as exact hexadecimal float literals, each
/// member braced as a LookupTable2D or a std::array, for the brace initializer that includes it.
std::string baked_table_source(const BakedTable& table);

}  // namespace glint
