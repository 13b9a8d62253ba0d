#pragma once

#include <cstddef>
#include <new>

namespace glint {

/// Memory for large arrays that rays read at random (BVH nodes, leaf triangles). Blocks of
/// 2 MiB or more are aligned to 2 MiB and advised to the kernel as transparent huge pages: a
/// traversal touches pages all over a 50 MB tree, and with 4 KiB pages nearly every node fetch
/// also misses the TLB. Smaller blocks are ordinary allocations.
void* allocate_huge_pages(std::size_t bytes);
void free_huge_pages(void* p) noexcept;

/// A std::allocator that takes its memory from allocate_huge_pages().
template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(allocate_huge_pages(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t) noexcept { free_huge_pages(p); }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

}  // namespace glint
