#include "base/huge_pages.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace glint {
namespace {

constexpr std::uintptr_t two_mib = std::uintptr_t(2) << 20;

/// The VmFlags line of the mapping of /proc/self/smaps that holds address p ("" if none).
std::string vm_flags_of(const void* p) {
    std::ifstream smaps("/proc/self/smaps");
    const auto address = reinterpret_cast<std::uintptr_t>(p);
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
            inside = lo <= address && address < hi;
        } else if (inside && line.rfind("VmFlags:", 0) == 0) {
            return line;
        }
    }
    return "";
}

TEST(HugePages, LargeBlocksAreAlignedAndAdvised) {
    const std::size_t bytes = 5 * two_mib + 123;
    char* p = static_cast<char*>(allocate_huge_pages(bytes));
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % two_mib, 0u);
    std::memset(p, 0x5a, bytes);  // All of it is usable.
    EXPECT_EQ(p[bytes - 1], 0x5a);
#if defined(__linux__)
    // madvise(MADV_HUGEPAGE) marks the mapping "hg", whether or not the kernel has huge pages.
    EXPECT_NE(vm_flags_of(p).find(" hg"), std::string::npos) << vm_flags_of(p);
#endif
    free_huge_pages(p);
}

TEST(HugePages, SmallBlocksAreOrdinary) {
    void* p = allocate_huge_pages(100);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
    std::memset(p, 1, 100);
    free_huge_pages(p);
    free_huge_pages(allocate_huge_pages(0));  // Zero bytes: a valid block all the same.
}

TEST(HugePages, AllocatorBacksAVector) {
    std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> values;
    for (std::uint32_t i = 0; i < 3'000'000; ++i) values.push_back(i * 7u);
    for (std::uint32_t i = 0; i < values.size(); i += 9973) ASSERT_EQ(values[i], i * 7u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(values.data()) % two_mib, 0u);
}

}  // namespace
}  // namespace glint
