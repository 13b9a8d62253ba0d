#include "accel/bvh.h"

#include <immintrin.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "accel/binary_traversal.h"
#include "accel/presplit.h"
#include "base/parallel_for.h"

namespace glint {
namespace {

// Nodes of at least this many triangles are binned on several threads, when the build has them.
constexpr std::size_t parallel_binning_size = 32768;

/// A triangle's box and centroid, each in an SSE register's four lanes (the fourth unused), so
/// that binning extends a bin's boxes with one min and one max.
struct alignas(16) BuildPrim {
    float lo[4], hi[4], centre[4];
    Aabb bounds() const { return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
    glm::vec3 centroid() const { return {centre[0], centre[1], centre[2]}; }
};

/// A Bin while binning: its boxes in SSE registers. Operands are ordered so that _mm_min_ps
/// and _mm_max_ps pick what glm::min and glm::max (Aabb::extend) pick, signed zeros included.
struct SimdBin {
    __m128 lo = _mm_set1_ps(std::numeric_limits<float>::infinity()), hi = -lo, clo = lo, chi = hi;
    uint32_t count = 0;

    void extend(__m128 box_lo, __m128 box_hi, __m128 centre) {
        lo = _mm_min_ps(box_lo, lo);
        hi = _mm_max_ps(box_hi, hi);
        clo = _mm_min_ps(centre, clo);
        chi = _mm_max_ps(centre, chi);
        ++count;
    }
    void extend(const SimdBin& b) {
        lo = _mm_min_ps(b.lo, lo);
        hi = _mm_max_ps(b.hi, hi);
        clo = _mm_min_ps(b.clo, clo);
        chi = _mm_max_ps(b.chi, chi);
        count += b.count;
    }
};

glm::vec3 xyz(__m128 v) {
    alignas(16) float f[4];
    _mm_store_ps(f, v);
    return {f[0], f[1], f[2]};
}

struct Bin {
    Aabb bounds;   ///< Of the triangles.
    Aabb centres;  ///< Of their centroids: a child's centroid box, without another pass.
    uint32_t count = 0;
};

struct Split {
    int axis = -1;
    int bin = 0;  ///< Primitives in bins [0, bin) go left.
    float cost = std::numeric_limits<float>::infinity();
};

/// The bin of centroid coordinate c. Clamped in float before the cast, which would be undefined
/// for NaN or out-of-range values: centroids closer than bins / FLT_MAX make scale infinite, and
/// then (c - lo) * scale is 0 * inf = NaN for the lowest one (bin 0) and +inf for the others.
int bin_of(float c, float lo, float scale, int bins) {
    const float b = (c - lo) * scale;
    return b > 0.0f ? int(std::min(b, float(bins - 1))) : 0;
}

/// The SAH cost of testing `count` triangles: the number of packets they fill.
float packets(uint32_t count, const BvhOptions& opt) {
    return float((count + uint32_t(opt.packet_size) - 1) / uint32_t(opt.packet_size));
}

/// A node to build over ids [begin, end), with its box and centroid box when the parent's
/// bins already gave them (known = false: computed by a pass over the range).
struct Task {
    uint32_t node, begin, end;
    int depth;
    Aabb bounds, centres;
    bool known = false;
};

/// The binned SAH build of one subtree into a node array, with scratch space reused across
/// nodes. Tasks no larger than `defer_size` are not built but handed back, for another thread.
class SubtreeBuilder {
  public:
    /// `bin_threads` > 1 bins large nodes on that many threads (for the top of the tree, which
    /// is built before there are subtrees to share out).
    SubtreeBuilder(std::span<const BuildPrim> prims, std::span<uint32_t> ids, const BvhOptions& opt,
                   int bin_threads = 1)
        : prims_(prims),
          ids_(ids),
          opt_(opt),
          bin_threads_(bin_threads),
          bins_(3 * opt.bins),
          right_cost_(opt.bins) {}

    /// Builds the subtree of `root`, whose node already exists in `nodes`; returns its depth.
    int build(std::vector<BvhNode>& nodes, Task root, uint32_t defer_size,
              std::vector<Task>* deferred) {
        int depth = root.depth;
        std::vector<Task> stack{root};
        while (!stack.empty()) {
            Task task = stack.back();
            stack.pop_back();
            const uint32_t count = task.end - task.begin;
            if (deferred && count <= defer_size && task.node != root.node) {
                deferred->push_back(task);
                continue;
            }
            depth = std::max(depth, task.depth);
            if (!task.known) {
                for (uint32_t i = task.begin; i < task.end; ++i) {
                    task.bounds.extend(prims_[ids_[i]].bounds());
                    task.centres.extend(prims_[ids_[i]].centroid());
                }
            }
            const Aabb& bounds = task.bounds;
            nodes[task.node] = {bounds, task.begin, count};
            if (count <= 1 || task.depth >= max_bvh_depth) continue;
            // A split costs at least the traversal cost, so a leaf no dearer than that stays a
            // leaf without binning: the same tree, and most nodes are that small.
            if (count <= uint32_t(opt_.max_leaf_size) &&
                packets(count, opt_) <= opt_.traversal_cost)
                continue;

            const std::span<const uint32_t> range(ids_.data() + task.begin, count);
            const Split split = find_split(range, task.centres);
            const float leaf_cost = packets(count, opt_);
            const float split_cost = opt_.traversal_cost + split.cost / bounds.half_area();
            Task left{0, task.begin, 0, task.depth + 1, {}, {}, false};
            Task right{0, 0, task.end, task.depth + 1, {}, {}, false};
            if (split.axis >= 0 &&
                (split_cost < leaf_cost || count > uint32_t(opt_.max_leaf_size))) {
                const int axis = split.axis;
                const float lo = task.centres.lo[axis];
                const float scale = float(opt_.bins) / (task.centres.hi[axis] - lo);
                auto first_right = std::partition(
                    ids_.begin() + task.begin, ids_.begin() + task.end, [&](uint32_t id) {
                        return bin_of(prims_[id].centre[axis], lo, scale, opt_.bins) < split.bin;
                    });
                left.end = right.begin = uint32_t(first_right - ids_.begin());
                // The children's boxes are the unions of their bins'.
                const Bin* bins = &bins_[axis * opt_.bins];
                for (int b = 0; b < opt_.bins; ++b) {
                    Task& side = b < split.bin ? left : right;
                    side.bounds.extend(bins[b].bounds);
                    side.centres.extend(bins[b].centres);
                }
                left.known = right.known = true;
            } else if (count > uint32_t(opt_.max_leaf_size)) {
                // All centroids coincide: no plane separates them, so halve the list instead.
                left.end = right.begin = task.begin + count / 2;
            } else {
                continue;  // Stays a leaf.
            }
            left.node = uint32_t(nodes.size());
            right.node = left.node + 1;
            nodes.push_back({});
            nodes.push_back({});
            nodes[task.node].first = left.node;
            nodes[task.node].count = 0;
            stack.push_back(left);
            stack.push_back(right);
        }
        return depth;
    }

  private:
    /// The binned SAH sweep of Wald (2007): bin centroids on all three axes in one pass over
    /// the triangles, then sweep left and right prefix areas. The bins of every axis are kept,
    /// for the children's boxes.
    Split find_split(std::span<const uint32_t> ids, const Aabb& centres) {
        Split best;
        const int n = opt_.bins;
        glm::vec3 scale;
        for (int axis = 0; axis < 3; ++axis) {
            const float extent = centres.hi[axis] - centres.lo[axis];
            scale[axis] = extent > 0.0f ? float(n) / extent : 0.0f;
        }
        // bin_of() for three axes at once: max returns its second operand, 0, for a NaN.
        const __m128 lo = _mm_setr_ps(centres.lo.x, centres.lo.y, centres.lo.z, 0.0f);
        const __m128 to_bin = _mm_setr_ps(scale.x, scale.y, scale.z, 0.0f);
        const __m128 last_bin = _mm_set1_ps(float(n - 1));
        auto bin_range = [&](std::span<const uint32_t> range, std::span<SimdBin> bins) {
            for (uint32_t id : range) {
                const BuildPrim& prim = prims_[id];
                const __m128 centre = _mm_load_ps(prim.centre);
                const __m128 box_lo = _mm_load_ps(prim.lo), box_hi = _mm_load_ps(prim.hi);
                const __m128 b = _mm_mul_ps(_mm_sub_ps(centre, lo), to_bin);
                alignas(16) int index[4];
                _mm_store_si128(
                    reinterpret_cast<__m128i*>(index),
                    _mm_cvttps_epi32(_mm_min_ps(_mm_max_ps(b, _mm_setzero_ps()), last_bin)));
                for (int axis = 0; axis < 3; ++axis)
                    bins[axis * n + index[axis]].extend(box_lo, box_hi, centre);
            }
        };
        std::vector<SimdBin> binned(bins_.size());
        if (bin_threads_ > 1 && ids.size() >= parallel_binning_size) {
            // Chunks bin into bins of their own, merged after: boxes merge by min and max and
            // counts by sums, so the bins (and the tree) are exactly the sequential ones.
            const std::size_t chunks = 4 * std::size_t(bin_threads_);
            const std::size_t chunk = (ids.size() + chunks - 1) / chunks;
            std::vector<SimdBin> local(chunks * bins_.size());
            parallel_for_index(int(chunks), bin_threads_, [&](int c) {
                const std::size_t begin = std::min(ids.size(), c * chunk);
                const std::size_t end = std::min(ids.size(), begin + chunk);
                bin_range(ids.subspan(begin, end - begin),
                          std::span<SimdBin>(local).subspan(c * bins_.size(), bins_.size()));
            });
            for (std::size_t c = 0; c < chunks; ++c)
                for (std::size_t b = 0; b < bins_.size(); ++b)
                    binned[b].extend(local[c * bins_.size() + b]);
        } else {
            bin_range(ids, binned);
        }
        for (std::size_t b = 0; b < bins_.size(); ++b)
            bins_[b] = {{xyz(binned[b].lo), xyz(binned[b].hi)},
                        {xyz(binned[b].clo), xyz(binned[b].chi)},
                        binned[b].count};
        for (int axis = 0; axis < 3; ++axis) {
            if (!(centres.hi[axis] - centres.lo[axis] > 0.0f)) continue;
            const Bin* bins = &bins_[axis * n];
            // right_cost[i] = area x count of bins [i, bins).
            Aabb acc;
            uint32_t count = 0;
            for (int i = n - 1; i > 0; --i) {
                acc.extend(bins[i].bounds);
                count += bins[i].count;
                right_cost_[i] = acc.half_area() * packets(count, opt_);
            }
            acc = Aabb{};
            count = 0;
            for (int i = 1; i < n; ++i) {
                acc.extend(bins[i - 1].bounds);
                count += bins[i - 1].count;
                const float cost = acc.half_area() * packets(count, opt_) + right_cost_[i];
                if (count > 0 && count < ids.size() && cost < best.cost) best = {axis, i, cost};
            }
        }
        return best;
    }

    std::span<const BuildPrim> prims_;
    std::span<uint32_t> ids_;
    const BvhOptions& opt_;
    int bin_threads_;
    std::vector<Bin> bins_;  ///< bins per axis, axis after axis.
    std::vector<float> right_cost_;
};

/// Subtrees of at most this many triangles are built as separate tasks: a function of n only,
/// so that the layout never depends on the thread count.
uint32_t deferred_subtree_size(std::size_t n) {
    return uint32_t(std::max<std::size_t>(4096, n / 32));
}

/// The binned SAH tree over primitives by their boxes; those not `usable` are left out.
BvhTree build_over(std::span<const BuildPrim> prims, const std::vector<char>& usable,
                   const BvhOptions& opt, int threads) {
    const std::size_t count = prims.size();
    BvhTree tree;
    std::vector<uint32_t>& ids = tree.prim_ids;
    ids.reserve(count);
    for (uint32_t i = 0; i < count; ++i)
        if (usable[i]) ids.push_back(i);
    if (ids.empty()) return tree;  // Nothing to hit; traversal checks for the empty tree.

    // The top of the tree, one node at a time (each binned on all threads); subtrees below the
    // deferral size are collected.
    std::vector<BvhNode>& nodes = tree.nodes;
    nodes.reserve(2 * ids.size() / std::max(1, opt.max_leaf_size / 2) + 1);
    nodes.push_back({});
    std::vector<Task> deferred;
    tree.depth = SubtreeBuilder(prims, ids, opt, threads)
                     .build(nodes, {0, 0, uint32_t(ids.size()), 1, {}, {}, false},
                            deferred_subtree_size(ids.size()), &deferred);

    // The subtrees, in parallel: each into its own array (root at 0) over its own range of ids.
    struct Subtree {
        std::vector<BvhNode> nodes;
        int depth = 0;
    };
    std::vector<Subtree> subtrees(deferred.size());
    parallel_for_index(int(deferred.size()), threads, [&](int i) {
        const Task& task = deferred[i];
        Subtree& sub = subtrees[i];
        sub.nodes.reserve(2 * (task.end - task.begin) / std::max(1, opt.max_leaf_size / 2) + 1);
        sub.nodes.push_back({});
        sub.depth =
            SubtreeBuilder(prims, ids, opt)
                .build(sub.nodes,
                       {0, task.begin, task.end, task.depth, task.bounds, task.centres, task.known},
                       0, nullptr);
    });

    // Stitched in task order: the root goes to its placeholder, the rest after the nodes so far,
    // with inner nodes' child indices moved along.
    for (std::size_t i = 0; i < subtrees.size(); ++i) {
        const std::vector<BvhNode>& sub = subtrees[i].nodes;
        const uint32_t offset = uint32_t(nodes.size()) - 1;  // Local index k lands at offset + k.
        auto relocated = [&](BvhNode n) {
            if (!n.is_leaf()) n.first += offset;
            return n;
        };
        nodes[deferred[i].node] = relocated(sub[0]);
        for (std::size_t k = 1; k < sub.size(); ++k) nodes.push_back(relocated(sub[k]));
        tree.depth = std::max(tree.depth, subtrees[i].depth);
    }
    return tree;
}

/// A box as a build primitive: its corners and centre in SSE lanes.
BuildPrim build_prim(const Aabb& box) {
    BuildPrim prim;
    const glm::vec3 centre = box.centre();
    for (int a = 0; a < 3; ++a) {
        prim.lo[a] = box.lo[a];
        prim.hi[a] = box.hi[a];
        prim.centre[a] = centre[a];
    }
    prim.lo[3] = prim.hi[3] = prim.centre[3] = 0.0f;
    return prim;
}

}  // namespace

BvhTree build_bvh_tree(std::span<const Triangle> triangles, const BvhOptions& opt) {
    const int threads = opt.threads > 0 ? opt.threads : hardware_threads();
    // With a split budget the build runs over the triangles' pieces and maps them back to
    // triangles at the end; without, over the finite triangles themselves (a pass less, which
    // saved 10% of the build on 2M triangles).
    const bool split = opt.split_budget > 0.0f;
    const std::vector<TrianglePiece> pieces =
        split ? presplit_triangles(triangles, opt.split_budget, threads)
              : std::vector<TrianglePiece>{};
    const std::size_t count = split ? pieces.size() : triangles.size();
    std::vector<BuildPrim> prims(count);
    std::vector<char> finite(count, 1);  // Pieces are of finite triangles only.
    parallel_for_chunks(count, 65536, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            // NaN/Inf corners can never be hit; keep them out.
            if (!split && !(finite[i] = is_finite(triangles[i]))) continue;
            prims[i] = build_prim(split ? pieces[i].bounds : bounds_of(triangles[i]));
        }
    });
    BvhTree tree = build_over(prims, finite, opt, threads);
    if (split)
        for (uint32_t& id : tree.prim_ids) id = pieces[id].prim;
    return tree;
}

BvhTree build_bvh_tree(std::span<const Aabb> boxes, const BvhOptions& opt) {
    const int threads = opt.threads > 0 ? opt.threads : hardware_threads();
    std::vector<BuildPrim> prims(boxes.size());
    std::vector<char> usable(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Aabb& box = boxes[i];
        const float sum = box.lo.x + box.lo.y + box.lo.z + box.hi.x + box.hi.y + box.hi.z;
        usable[i] = !box.empty() && std::isfinite(sum);
        prims[i] = build_prim(box);
    }
    return build_over(prims, usable, opt, threads);
}

Bvh::Bvh(std::span<const Triangle> triangles, const BvhOptions& opt) {
    BvhTree tree = build_bvh_tree(triangles, opt);
    nodes_ = std::move(tree.nodes);
    prim_ids_ = std::move(tree.prim_ids);
    depth_ = tree.depth;
    triangles_.reserve(prim_ids_.size());
    for (uint32_t id : prim_ids_) triangles_.push_back(prepare(triangles[id]));
}

template <bool any_hit>
std::optional<Hit> Bvh::traverse(const Ray& ray_in) const {
    Ray ray = ray_in;
    std::optional<Hit> best;
    const glm::vec3 sum = ray.origin + ray.dir;  // NaN or inf in any component shows up here.
    if (nodes_.empty() || !std::isfinite(sum.x + sum.y + sum.z) || !(ray.t_min <= ray.t_max))
        return best;
    const glm::vec3 inv_dir = inverse_direction(ray.dir);
    const RayFrame frame = make_ray_frame(ray);
    const std::optional<FusedSlabRay> fused =
        fused_slab_tests ? fused_slab_ray(ray.origin, inv_dir) : std::nullopt;
    auto entry = [&](const Aabb& box) {
        return fused ? fused_slab_entry(box, *fused, ray.t_min, ray.t_max)
                     : slab_entry(box, ray.origin, inv_dir, ray.t_min, ray.t_max);
    };
    walk_binary_bvh(nodes_, ray.t_max, entry, [&](const Node& node) {
        for (uint32_t i = node.first; i < node.first + node.count; ++i) {
            if (prim_ids_[i] == ray.skip_prim) continue;
            const auto h = glint::intersect(triangles_[i], frame, ray.t_min, ray.t_max);
            if (h && replaces(best, h->t, prim_ids_[i])) {
                best = Hit{h->t, h->u, h->v, prim_ids_[i]};
                if constexpr (any_hit) return true;
                ray.t_max = h->t;
            }
        }
        return false;
    });
    return best;
}

std::size_t Bvh::estimated_build_bytes(std::size_t n, float split_budget) {
    // Build temporaries (pieces, boxes, centroids, ids) plus the result: prepared triangles, ids,
    // and at most 2 nodes per piece.
    return max_pieces(n, split_budget) *
           (sizeof(TrianglePiece) + sizeof(BuildPrim) + sizeof(uint32_t) +
            sizeof(PreparedTriangle) + sizeof(uint32_t) + 2 * sizeof(Node));
}

std::optional<Hit> Bvh::intersect(const Ray& ray) const {
    return traverse<false>(ray);
}

bool Bvh::occluded(const Ray& ray) const {
    return traverse<true>(ray).has_value();
}

std::size_t Bvh::memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + triangles_.capacity() * sizeof(PreparedTriangle) +
           prim_ids_.capacity() * sizeof(uint32_t);
}

}  // namespace glint
