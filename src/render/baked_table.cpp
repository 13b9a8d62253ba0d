#include "render/baked_table.h"

#include <cstdio>

#include "render/dielectric.h"
#include "render/microfacet.h"
#include "render/sheen.h"

namespace glint {

std::vector<BakedTable> baked_tables(bool recompute) {
    return {ggx::albedo_table(recompute), sheen::albedo_table(recompute),
            dielectric_albedo_table(recompute)};
}

std::string baked_table_source(const BakedTable& table) {
    std::string out = "// " + table.file +
                      ": written by glint-bake-tables (src/render/baked_table.h). Do not edit.\n";
    std::size_t next = 0;
    for (const std::size_t count : table.parts) {
        out += "{{\n";
        for (std::size_t i = 0; i < count; ++i, ++next) {
            char literal[32];
            std::snprintf(literal, sizeof literal, "%af,", double(table.values[next]));
            out += (i % 4 == 0 ? "    " : " ") + std::string(literal) + (i % 4 == 3 ? "\n" : "");
        }
        if (count % 4 != 0) out += "\n";
        out += "}},\n";
    }
    return out;
}

}  // namespace glint
