// glint-bake-tables DIR: computes every precomputed table of render/baked_table.h by the code
// that derives it and writes each to its file in DIR (src/render/baked), to be committed when
// that code changes; a test holds the shipped files to the code.

#include <fstream>
#include <iostream>

#include "render/baked_table.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: glint-bake-tables DIR (the source's src/render/baked)\n";
        return 2;
    }
    for (const glint::BakedTable& table : glint::baked_tables(true)) {
        const std::string path = std::string(argv[1]) + "/" + table.file;
        std::ofstream out(path);
        out << glint::baked_table_source(table);
        if (!out.flush()) {
            std::cerr << "glint-bake-tables: " << path << ": cannot write\n";
            return 1;
        }
        std::cout << path << ": " << table.values.size() << " values\n";
    }
    return 0;
}
