// The tables shipped in src/render/baked/ against the code that derives them
// (render/baked_table.h): a change to that code without `glint-bake-tables src/render/baked`
// fails here.

#include "render/baked_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace glint {
namespace {

TEST(BakedTable, TheShippedTablesAreWhatTheCodeComputes) {
    const std::vector<BakedTable> shipped = baked_tables(false);
    const std::vector<BakedTable> computed = baked_tables(true);
    ASSERT_EQ(shipped.size(), computed.size());
    for (std::size_t t = 0; t < shipped.size(); ++t) {
        const BakedTable& a = shipped[t];
        const BakedTable& b = computed[t];
        EXPECT_EQ(a.file, b.file);
        EXPECT_EQ(a.parts, b.parts) << a.file;
        ASSERT_EQ(a.values.size(), b.values.size()) << a.file;
        EXPECT_EQ(std::accumulate(a.parts.begin(), a.parts.end(), std::size_t(0)), a.values.size())
            << a.file;
        // Another libm may round a last bit differently; a stale table is off by far more.
        float worst = 0.0f;
        for (std::size_t i = 0; i < a.values.size(); ++i)
            worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
        EXPECT_LE(worst, 1e-6f) << a.file << ": run glint-bake-tables src/render/baked";
        EXPECT_GT(*std::max_element(a.values.begin(), a.values.end()), 0.5f) << a.file;
    }
}

TEST(BakedTable, ItsSourceHoldsEveryValueExactly) {
    const BakedTable table{"t.inc", {0.1f, -2.5f, 1e-30f, 3.0f, 0.0f}, {3, 2}};
    const std::string text = baked_table_source(table);
    EXPECT_NE(text.find("{{\n    0x1.99999ap-4f, -0x1.4p+1f, 0x1.4484cp-100f,\n}},\n{{\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("0x1.8p+1f, 0x0p+0f,\n}},\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace glint
