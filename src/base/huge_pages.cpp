#include "base/huge_pages.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace glint {
namespace {

constexpr std::size_t huge_page = std::size_t(2) << 20;

}  // namespace

void* allocate_huge_pages(std::size_t bytes) {
    // Every block comes from aligned_alloc, so that free_huge_pages() need not know its size.
    const bool huge = bytes >= huge_page;
    const std::size_t alignment = huge ? huge_page : alignof(std::max_align_t) * 4;
    const std::size_t rounded = (bytes + alignment - 1) / alignment * alignment;
    void* p = std::aligned_alloc(alignment, rounded == 0 ? alignment : rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // Only advice: where the kernel has no huge pages to give, the block stays in small ones.
    if (huge) madvise(p, rounded, MADV_HUGEPAGE);
#endif
    return p;
}

void free_huge_pages(void* p) noexcept {
    std::free(p);
}

}  // namespace glint
