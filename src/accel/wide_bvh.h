#pragma once

#include <span>
#include <vector>

#include "accel/accelerator.h"
#include "accel/bvh.h"
#include "geometry/triangle.h"

namespace glint {

/// A 4-wide BVH for fast traversal: the binned-SAH binary tree collapsed so that every node holds
/// up to four children, whose boxes are tested together with SSE, visited nearest first; leaves
/// hold triangles in packets of four in SoA layout, tested together by the same per-edge Cramer
/// arithmetic as intersect() in geometry/triangle.h, operation for operation, so that hits (t and
/// barycentrics) are bit-identical to the scalar intersector's.
class WideBvh final : public Accelerator {
  public:
    explicit WideBvh(std::span<const Triangle> triangles, const BvhOptions& options = {});

    std::optional<Hit> intersect(const Ray& ray) const override;
    bool occluded(const Ray& ray) const override;
    std::size_t memory_bytes() const override;

    static std::size_t estimated_build_bytes(std::size_t n);

    /// Four triangles, SoA: p[corner][axis][lane], n[axis][lane]; unused lanes are degenerate.
    struct alignas(16) Packet {
        float p[3][3][4];
        float n[3][4];
        uint32_t prim[4];
    };
    /// Four child boxes, SoA, and what each child is.
    struct alignas(16) Node {
        float lo[3][4];
        float hi[3][4];
        uint32_t child[4];  ///< Inner: node index. Leaf: first packet. Empty slot: ~0.
        uint32_t count[4];  ///< Leaf: number of packets (> 0). Inner and empty: 0.
    };

  private:
    template <bool any_hit>
    std::optional<Hit> traverse(const Ray& ray) const;

    std::vector<Node> nodes_;
    std::vector<Packet> packets_;
};

}  // namespace glint
