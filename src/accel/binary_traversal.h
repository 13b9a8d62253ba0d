#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "accel/bvh.h"
#include "geometry/aabb.h"

namespace glint {

/// Walks a binary BVH (nodes[0] the root; not empty) front to back for one ray: the nearer child
/// first, the farther one pushed if the ray enters it at all, and popped only while the ray,
/// whose `t_max` the leaves shorten as they find hits, still reaches it. `entry(box)` is the slab
/// test's entry distance at the current t_max (+inf: missed); `leaf(node)` tests a leaf's
/// primitives and returns true to end the walk (an any-hit query's first hit).
template <class Entry, class Leaf>
void walk_binary_bvh(std::span<const BvhNode> nodes, const float& t_max, Entry entry, Leaf leaf) {
    constexpr float miss = std::numeric_limits<float>::infinity();
    if (entry(nodes[0].bounds) == miss) return;
    struct Pushed {
        uint32_t node;
        float t_enter;
    };
    std::array<Pushed, max_bvh_depth + 1> stack;
    int top = 0;
    uint32_t current = 0;
    for (;;) {
        const BvhNode& node = nodes[current];
        if (node.is_leaf()) {
            if (leaf(node)) return;
        } else {
            const uint32_t l = node.first, r = node.first + 1;
            const float tl = entry(nodes[l].bounds), tr = entry(nodes[r].bounds);
            if (tl != miss && tr != miss) {
                const bool left_first = tl <= tr;
                stack[top++] = left_first ? Pushed{r, tr} : Pushed{l, tl};
                current = left_first ? l : r;
                continue;
            }
            if (tl != miss || tr != miss) {
                current = tl != miss ? l : r;
                continue;
            }
        }
        // Pop until a node that the (possibly shortened) ray still reaches.
        for (;;) {
            if (top == 0) return;
            const Pushed p = stack[--top];
            if (p.t_enter <= slab_cull_distance(t_max)) {
                current = p.node;
                break;
            }
        }
    }
}

}  // namespace glint
