#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "accel/accelerator.h"
#include "accel/bvh.h"
#include "base/huge_pages.h"
#include "geometry/triangle.h"

namespace glint {

/// Which instructions test a wide node's eight boxes: two SSE halves (any x86-64), or one AVX2
/// register when the build enables it (GLINT_AVX2). Both compute the build's slab test lane for
/// lane (fused, one FMA per plane, where the build has FMA), so they give the same bits.
enum class NodeIsa { sse, avx2 };

/// The fastest node test this build has.
NodeIsa best_node_isa();

/// An 8-wide BVH for fast traversal: the binned-SAH binary tree collapsed, by least surface
/// area, into nodes of up to eight children, whose boxes are tested together, visited nearest
/// first. Leaf triangles sit in one SoA array of four-lane packets, packed so that a leaf of n
/// triangles spans ceil(n / 4) packets (lanes of other leaves are masked off); a packet's four
/// lanes, or with AVX2 a two-packet leaf's eight, are tested at once by the same per-edge
/// Cramer arithmetic as intersect() in geometry/triangle.h, operation for operation, so that
/// hits (t and barycentrics) are bit-identical to the scalar one's. Each lane also holds
/// prepare()'s normal, which only candidate hits read: computing it in double there instead cost
/// 2-8% of the ray rate, and the smaller tree of the least-area collapse left room for it within 64
/// bytes per triangle.
class WideBvh final : public Accelerator {
  public:
    explicit WideBvh(std::span<const Triangle> triangles, const BvhOptions& options = {},
                     NodeIsa isa = best_node_isa());

    std::optional<Hit> intersect(const Ray& ray) const override;
    bool occluded(const Ray& ray) const override;
    std::size_t memory_bytes() const override;

    static std::size_t estimated_build_bytes(std::size_t n, float split_budget = 0.0f);

    static constexpr int width = 8;

    /// Four triangle slots, SoA: p[corner][axis][lane], and n[axis][lane] prepare()'s normal
    /// (needed only for candidate hits); unused slots are all zero.
    struct alignas(16) Packet {
        float p[3][3][4];
        float n[3][4];
        uint32_t prim[4];
        /// Puts a triangle's corners and prepare()'s normal in lane `lane`.
        void set_lane(int lane, const Triangle& t);
    };
    /// Eight child boxes, SoA, and what each child is.
    struct alignas(64) Node {
        float lo[3][width];
        float hi[3][width];
        /// What each child is, packed so that traversal moves one word per child: an inner
        /// node's index << 4, or a leaf's first triangle slot << 4 | its triangle count (1-8).
        uint32_t ref[width];
        uint32_t used;  ///< Bit k set when slot k holds a child.
    };
    /// The largest node index or triangle slot a ref can hold.
    static constexpr uint32_t max_ref_index = (1u << 28) - 1;

    /// The storage of nodes and packets: huge pages, as traversal reads them at random.
    template <class T>
    using Array = std::vector<T, HugePageAllocator<T>>;

    /// Moves the tree to new corners of the same triangles (an animation's next pose): every
    /// box is recomputed bottom-up from the triangles it holds, the tree's shape is kept. Hits
    /// are then exactly those a new build would give (ties go by triangle index whatever the
    /// shape), but traversal slows as the boxes stop fitting the motion; surface_cost() says by
    /// how much. `triangles` must be the span the tree was built from, re-posed. The root's
    /// subtrees are refitted on `threads` threads (0 = all); the result does not depend on it.
    void refit(std::span<const Triangle> triangles, int threads = 0);

    /// The tree's SAH cost relative to its root box: the summed surface area of every child box
    /// (a leaf's weighted by its packets), over the root's. A traversal estimate to compare
    /// refits with the build they started from.
    double surface_cost() const;

    std::size_t node_count() const { return nodes_.size(); }
    std::size_t packet_count() const { return packets_.size(); }

  private:
    template <bool any_hit, NodeIsa isa>
    std::optional<Hit> traverse(const Ray& ray) const;
    template <bool any_hit>
    std::optional<Hit> dispatch(const Ray& ray) const;

    Array<Node> nodes_;
    Array<Packet> packets_;
    NodeIsa isa_;
};

}  // namespace glint
