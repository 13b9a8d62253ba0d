#pragma once

#include <span>
#include <vector>

#include "accel/accelerator.h"
#include "geometry/aabb.h"
#include "geometry/triangle.h"

namespace glint {

/// Build settings for the BVH.
struct BvhOptions {
    int bins = 16;             ///< SAH bins per axis.
    int max_leaf_size = 8;     ///< A node with more triangles is always split, if it can be.
    float traversal_cost = 1;  ///< Cost of visiting a node, relative to one triangle test.
    /// Triangles tested at once in a leaf: the SAH counts a leaf's cost in packets of this many.
    int packet_size = 1;
    /// Build threads (0 = all hardware threads). The tree is the same for any number.
    int threads = 0;
    /// Extra pieces, per triangle, that pre-splitting may cut badly fitting triangles into
    /// (presplit_triangles in accel/presplit.h); 0 builds over whole triangles.
    float split_budget = 0.0f;
};

/// A node of a flat binary BVH: children adjacent, left first.
struct BvhNode {
    Aabb bounds;
    uint32_t first;  ///< Leaf: first triangle; inner node: index of the left child.
    uint32_t count;  ///< Leaf: number of triangles; 0 for an inner node.
    bool is_leaf() const { return count != 0; }
};

/// The deepest tree build_bvh_tree makes: it turns a node into a leaf at this depth.
inline constexpr int max_bvh_depth = 96;

/// A binary BVH's topology: nodes (nodes[0] is the root; empty: no triangles), the leaf order
/// of the triangles (leaf order -> the caller's index; with pre-splitting, a triangle may be
/// in several leaves, and twice in one) and the depth.
struct BvhTree {
    std::vector<BvhNode> nodes;
    std::vector<uint32_t> prim_ids;
    int depth = 0;
};

/// Builds the tree with the binned SAH (Wald 2007). Subtrees below a size that depends only on
/// the number of triangles are built in parallel and laid out in a fixed order, so the result
/// is bit for bit the same for any number of threads.
BvhTree build_bvh_tree(std::span<const Triangle> triangles, const BvhOptions& options);
/// The same build over boxes (of instances, say): prim_ids index `boxes`; empty and
/// non-finite boxes are left out.
BvhTree build_bvh_tree(std::span<const Aabb> boxes, const BvhOptions& options);

/// A binary BVH over triangles, built with the binned surface-area heuristic, stored as a flat
/// array of nodes (children adjacent, left first) with the triangles reordered into leaf order.
class Bvh final : public Accelerator {
  public:
    explicit Bvh(std::span<const Triangle> triangles, const BvhOptions& options = {});

    /// An upper estimate of the memory a build over n triangles needs at its peak, so that
    /// callers can refuse a scene before the kernel kills the process.
    /// With pre-splitting, for the most pieces the budget allows.
    static std::size_t estimated_build_bytes(std::size_t n, float split_budget = 0.0f);

    std::optional<Hit> intersect(const Ray& ray) const override;
    bool occluded(const Ray& ray) const override;
    std::size_t memory_bytes() const override;

    /// Number of nodes and maximum depth, for `glint info` and tests.
    std::size_t node_count() const { return nodes_.size(); }
    int depth() const { return depth_; }

    using Node = BvhNode;

    /// The tree, for building other layouts from it (nodes_[0] is the root; empty: no triangles).
    const std::vector<Node>& nodes() const { return nodes_; }
    /// Leaf order -> the caller's triangle index.
    const std::vector<uint32_t>& prim_ids() const { return prim_ids_; }

  private:
    template <bool any_hit>
    std::optional<Hit> traverse(const Ray& ray) const;

    std::vector<Node> nodes_;
    std::vector<PreparedTriangle> triangles_;  ///< In leaf order.
    std::vector<uint32_t> prim_ids_;           ///< Leaf order -> caller's triangle index.
    int depth_ = 0;
};

}  // namespace glint
