#include "accel/wide_bvh.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "accel/presplit.h"
#include "accel/wide_bvh_kernels.h"
#include "base/parallel_for.h"

namespace glint {
namespace {

constexpr float inf = std::numeric_limits<float>::infinity();
// Each level of the tree pops one entry and pushes at most eight; the binary tree the wide one
// is collapsed from is at most 96 deep, so this bounds the stack with room to spare.
constexpr int max_stack = 96 * (WideBvh::width - 1) + WideBvh::width;

/// An empty child slot: skipped by the node's `used` bits, not by its box (a box at +inf is
/// still entered by a ray whose t_max is +inf).
void clear_slot(WideBvh::Node& node, int k) {
    for (int a = 0; a < 3; ++a) {
        node.lo[a][k] = inf;
        node.hi[a][k] = inf;
    }
    node.ref[k] = 0;
    node.used &= ~(1u << k);
}

/// Child slot k's box.
Aabb slot_box(const WideBvh::Node& node, int k) {
    return {{node.lo[0][k], node.lo[1][k], node.lo[2][k]},
            {node.hi[0][k], node.hi[1][k], node.hi[2][k]}};
}

/// The most triangles a ref's four count bits can hold.
constexpr uint32_t max_leaf_triangles = 15;

/// A child's packed ref (see WideBvh::Node::ref).
uint32_t make_ref(uint32_t index, uint32_t count) {
    if (index > WideBvh::max_ref_index) throw std::length_error("WideBvh: too many triangles");
    // Leaves hold at most max_leaf_size = 8; only a tree at its depth limit could make more.
    if (count > max_leaf_triangles)
        throw std::length_error("WideBvh: a leaf of more than 15 triangles");
    return index << 4 | count;
}

/// Which binary nodes become wide nodes: the collapse of least SAH cost (Ylitie, Karras and
/// Laine 2017, "Efficient incoherent ray traversal on GPUs through compressed wide BVHs",
/// without their leaf merging, since the binary build never splits a node that fits one leaf).
/// The leaves are the binary tree's whatever the collapse, so the cost to minimise is the
/// summed surface area of the wide nodes: how many of them a random ray is expected to test.
/// cost(n, j) is the least such area below binary node n when its subtree fills at most j slots
/// of a wide node, a slot holding a leaf or a wide node of its own. The greedy collapse that
/// fills a node by opening its largest child left half the nodes with two children at the
/// bottom; this one makes 35-45% fewer nodes on the sample models.
class CollapsePlan {
  public:
    static constexpr int width = WideBvh::width;
    /// What the plan keeps per binary node (a tree over n triangles has fewer than 2n).
    static constexpr std::size_t bytes_per_node = width * (sizeof(float) + sizeof(uint8_t));

    explicit CollapsePlan(const std::vector<BvhNode>& bin)
        : bin_(bin), cost_(bin.size()), split_(bin.size()) {
        if (!bin.empty()) solve(0);
    }

    /// How many of the eight slots of inner node n's wide node its left child fills.
    int wide_split(uint32_t n) const { return split_[n][0]; }

    /// Appends the slots that binary node n's subtree fills when given at most j of them.
    void gather(uint32_t n, int j, std::array<uint32_t, width>& kids, int& count) const {
        const BvhNode& b = bin_[n];
        if (!b.is_leaf())
            while (j > 1 && split_[n][std::size_t(j - 1)] == 0) --j;
        if (j == 1 || b.is_leaf()) {
            kids[std::size_t(count++)] = n;
            return;
        }
        const int k = split_[n][std::size_t(j - 1)];
        gather(b.first, k, kids, count);
        gather(b.first + 1, j - k, kids, count);
    }

  private:
    using Costs = std::array<float, width>;  ///< [j - 1]: at most j slots.

    void solve(uint32_t n) {
        const BvhNode& b = bin_[n];
        if (b.is_leaf()) {
            cost_[n].fill(0.0f);
            split_[n].fill(0);
            return;
        }
        solve(b.first);
        solve(b.first + 1);
        const Costs& left = cost_[b.first];
        const Costs& right = cost_[b.first + 1];
        // The two children over at most j slots, the left one given k: the best k per j.
        Costs spread;
        std::array<uint8_t, width> spread_k{};
        for (int j = 2; j <= width; ++j) {
            // From k = 1, not from an infinite best: areas overflow to infinity (or NaN) in
            // scenes of huge coordinates, and every split must still name a valid k.
            float best = left[0] + right[std::size_t(j - 2)];
            spread_k[std::size_t(j - 1)] = 1;
            for (int k = 2; k < j; ++k) {
                const float c = left[std::size_t(k - 1)] + right[std::size_t(j - k - 1)];
                if (c < best) best = c, spread_k[std::size_t(j - 1)] = uint8_t(k);
            }
            spread[std::size_t(j - 1)] = best;
        }
        Costs& cost = cost_[n];
        std::array<uint8_t, width>& split = split_[n];
        // One slot: n is a wide node, its subtree over its own eight slots.
        cost[0] = b.bounds.half_area() + spread[width - 1];
        split[0] = spread_k[width - 1];
        for (std::size_t j = 1; j < width; ++j) {
            const bool spreads = spread[j] < cost[j - 1];  // Else fewer slots do as well.
            cost[j] = spreads ? spread[j] : cost[j - 1];
            split[j] = spreads ? spread_k[j] : 0;
        }
    }

    const std::vector<BvhNode>& bin_;
    std::vector<Costs> cost_;
    /// split_[n][0]: wide_split(n); split_[n][j - 1] for j >= 2: how many of j slots the left
    /// child fills, or 0 when fewer than j do as well.
    std::vector<std::array<uint8_t, width>> split_;
};

/// Collapses the binary tree as its CollapsePlan says, numbering wide nodes depth first with
/// children after their parent. Leaves are packed into the packet array as they are met, depth
/// first. Run once without arrays to count the nodes and packets, then with arrays of those sizes:
/// building into grown arrays and shrinking them after copied 100 MB on a 2M-triangle scene.
class Collapser {
  public:
    Collapser(const BvhTree& tree, const CollapsePlan& plan, std::span<const Triangle> triangles,
              WideBvh::Array<WideBvh::Node>* nodes = nullptr,
              WideBvh::Array<WideBvh::Packet>* packets = nullptr)
        : bin_(tree.nodes),
          plan_(plan),
          ids_(tree.prim_ids),
          triangles_(triangles),
          nodes_(nodes),
          packets_(packets) {}

    void run() {
        if (bin_.empty()) return;
        node_count_ = 1;
        if (bin_[0].is_leaf()) {  // A single leaf: one wide node with it in slot 0.
            clear_node(0);
            set_child(0, 0, 0);
            return;
        }
        build(0, 0);
    }

    std::size_t node_count() const { return node_count_; }
    std::size_t packet_count() const { return (next_slot_ + 3) / 4; }

  private:
    void build(uint32_t bin_index, uint32_t wide_index) {
        std::array<uint32_t, WideBvh::width> kids;
        int n = 0;
        const BvhNode& b = bin_[bin_index];
        const int k = plan_.wide_split(bin_index);
        plan_.gather(b.first, k, kids, n);
        plan_.gather(b.first + 1, WideBvh::width - k, kids, n);
        clear_node(wide_index);
        for (int i = 0; i < n; ++i) set_child(wide_index, i, kids[i]);
    }

    void clear_node(uint32_t wide_index) {
        if (!nodes_) return;
        for (int k = 0; k < WideBvh::width; ++k) clear_slot((*nodes_)[wide_index], k);
    }

    void set_child(uint32_t wide_index, int k, uint32_t bin_index) {
        const BvhNode& b = bin_[bin_index];
        const uint32_t ref =
            b.is_leaf() ? add_leaf(b.first, b.count) : make_ref(uint32_t(node_count_++), 0);
        if (nodes_) {
            WideBvh::Node& node = (*nodes_)[wide_index];
            for (int a = 0; a < 3; ++a) {
                node.lo[a][k] = b.bounds.lo[a];
                node.hi[a][k] = b.bounds.hi[a];
            }
            node.used |= 1u << k;
            node.ref[k] = ref;
        }
        if (!b.is_leaf()) build(bin_index, ref >> 4);
    }

    /// Places a leaf's triangles, each once (pre-splitting can put two pieces of one triangle
    /// in a leaf), at the next free slot from which they span the fewest packets
    /// (ceil(count / 4)); returns the leaf's ref.
    uint32_t add_leaf(uint32_t first, uint32_t count) {
        std::array<uint32_t, max_leaf_triangles> prims;
        uint32_t unique = 0;
        make_ref(0, count);  // Throws for a leaf too large.
        for (uint32_t i = first; i < first + count; ++i)
            if (std::find(prims.begin(), prims.begin() + unique, ids_[i]) == prims.begin() + unique)
                prims[unique++] = ids_[i];
        const uint32_t lane = next_slot_ % 4;
        if (lane != 0 && (unique > 4 || lane + unique > 4)) next_slot_ += 4 - lane;
        const uint32_t start = next_slot_;
        for (uint32_t i = 0; i < unique && packets_; ++i) {
            const uint32_t slot = start + i;
            WideBvh::Packet& packet = (*packets_)[slot / 4];
            packet.set_lane(int(slot % 4), triangles_[prims[i]]);
            packet.prim[slot % 4] = prims[i];
        }
        next_slot_ += unique;
        return make_ref(start, unique);
    }

    const std::vector<BvhNode>& bin_;
    const CollapsePlan& plan_;
    const std::vector<uint32_t>& ids_;
    std::span<const Triangle> triangles_;
    WideBvh::Array<WideBvh::Node>* nodes_;  ///< Null: count only.
    WideBvh::Array<WideBvh::Packet>* packets_;
    std::size_t node_count_ = 0;
    uint32_t next_slot_ = 0;
};

}  // namespace

void WideBvh::Packet::set_lane(int lane, const Triangle& t) {
    const PreparedTriangle prepared = prepare(t);
    const glm::vec3 corners[3] = {prepared.p0, prepared.p1, prepared.p2};
    for (int a = 0; a < 3; ++a) {
        for (int c = 0; c < 3; ++c) p[c][a][lane] = corners[c][a];
        n[a][lane] = prepared.n[a];
    }
}

NodeIsa best_node_isa() {
#ifdef __AVX2__
    return NodeIsa::avx2;
#else
    return NodeIsa::sse;
#endif
}

WideBvh::WideBvh(std::span<const Triangle> triangles, const BvhOptions& options, NodeIsa isa)
    : isa_(isa) {
    // A leaf holds up to eight triangles (two packets), and the SAH prices it as one test: the
    // AVX2 build tests both packets in one register, for about the cost of one. On
    // MetalRoughSpheres (1M triangles) pricing per packet of four instead made the tree 6%
    // larger and diffuse rays 6-8% slower.
    BvhOptions binary = options;
    binary.packet_size = 8;
    binary.max_leaf_size = 8;
    const BvhTree tree = build_bvh_tree(triangles, binary);
    const CollapsePlan plan(tree.nodes);
    Collapser count(tree, plan, triangles);
    count.run();
    nodes_.resize(count.node_count());
    packets_.resize(count.packet_count());
    Collapser(tree, plan, triangles, &nodes_, &packets_).run();
}

std::size_t WideBvh::estimated_build_bytes(std::size_t n, float split_budget) {
    return Bvh::estimated_build_bytes(n, split_budget) +
           max_pieces(n, split_budget) *
               (sizeof(Packet) / 2 + sizeof(Node) / 4 + 2 * CollapsePlan::bytes_per_node);
}

void WideBvh::refit(std::span<const Triangle> triangles, int threads) {
    // One node's boxes, from its triangles' corners (a leaf) or its child's boxes (an inner
    // node, already refitted).
    auto refit_node = [&](std::size_t i) {
        Node& node = nodes_[i];
        for (int k = 0; k < width; ++k) {
            if (!(node.used >> k & 1)) continue;
            const uint32_t ref = node.ref[k];
            Aabb box;
            if (const uint32_t count = ref & 15) {
                for (uint32_t slot = ref >> 4; slot < (ref >> 4) + count; ++slot) {
                    Packet& packet = packets_[slot / 4];
                    const Triangle& t = triangles[packet.prim[slot % 4]];
                    packet.set_lane(int(slot % 4), t);
                    for (const glm::vec3& corner : {t.p0, t.p1, t.p2}) box.extend(corner);
                }
            } else {
                const Node& child = nodes_[ref >> 4];
                for (int j = 0; j < width; ++j)
                    if (child.used >> j & 1) box.extend(slot_box(child, j));
            }
            for (int a = 0; a < 3; ++a) {
                node.lo[a][k] = box.lo[a];
                node.hi[a][k] = box.hi[a];
            }
        }
    };
    if (nodes_.empty()) return;
    // The collapse numbers nodes depth first, children after their parent, so each of the
    // root's inner children heads a run of consecutive nodes that no other run touches (nor
    // their leaves' packets): the runs are refitted in parallel, each backwards so that a
    // child comes before the node that holds it, and the root last.
    std::vector<std::size_t> heads;
    for (int k = 0; k < width; ++k)
        if ((nodes_[0].used >> k & 1) && !(nodes_[0].ref[k] & 15))
            heads.push_back(nodes_[0].ref[k] >> 4);
    std::sort(heads.begin(), heads.end());
    heads.push_back(nodes_.size());
    parallel_for_index(
        int(heads.size()) - 1, threads > 0 ? threads : hardware_threads(), [&](int r) {
            for (std::size_t i = heads[std::size_t(r) + 1]; i-- > heads[std::size_t(r)];)
                refit_node(i);
        });
    refit_node(0);
}

double WideBvh::surface_cost() const {
    double sum = 0.0;
    Aabb root;
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        for (int k = 0; k < width; ++k) {
            if (!(nodes_[i].used >> k & 1)) continue;
            const Aabb box = slot_box(nodes_[i], k);
            const uint32_t count = nodes_[i].ref[k] & 15;
            sum += double(box.half_area()) * (count ? double((count + 3) / 4) : 1.0);
            if (i == 0) root.extend(box);
        }
    const double area = root.half_area();
    return area > 0.0 ? sum / area : 0.0;
}

template <bool any_hit, NodeIsa isa>
std::optional<Hit> WideBvh::traverse(const Ray& ray) const {
    std::optional<Hit> best;
    const glm::vec3 sum = ray.origin + ray.dir;
    if (nodes_.empty() || !std::isfinite(sum.x + sum.y + sum.z) || !(ray.t_min <= ray.t_max))
        return best;
    const wide::SimdRay r = wide::make_simd_ray(ray);
    float t_max = ray.t_max;
    float t_cull = slab_cull_distance(t_max);  // Boxes entered beyond it hold no hit to keep.

    // Tests the triangles in the lanes of V (F4: one packet, F8: two; the argument only names
    // the type) from packet p on, those of `lanes` only, and keeps the nearest hit; true when an
    // any-hit query is answered.
    auto test_lanes = [&]<class V>(uint32_t p, int lanes, V) __attribute__((always_inline)) {
        V t{}, u{}, v{};
        const int hits =
            wide::intersect_lanes(&packets_[p], r.tri, lanes, ray.t_min, t_max, t, u, v);
        if (!hits) return false;
        float ts[V::lanes], us[V::lanes], vs[V::lanes];
        store(ts, t);
        store(us, u);
        store(vs, v);
        for (int lane = 0; lane < V::lanes; ++lane)
            if (hits >> lane & 1) {
                const uint32_t prim = packets_[p + lane / 4].prim[lane % 4];
                if (!replaces(best, ts[lane], prim)) continue;
                best = Hit{ts[lane], us[lane], vs[lane], prim};
                if constexpr (any_hit) return true;
                t_max = ts[lane];
                t_cull = slab_cull_distance(t_max);
            }
        return false;
    };

    // A child's address without a branch: which array it is in is as good as random.
    const char* const node_base = reinterpret_cast<const char*>(nodes_.data());
    const char* const packet_base = reinterpret_cast<const char*>(packets_.data());
    // Inlined by force: GCC takes a function whose only effect is a prefetch for one without
    // effects, and drops its calls (no prefetch reached the binary before this).
    auto prefetch = [&](uint32_t ref) __attribute__((always_inline)) {
        const bool leaf = ref & 15;
        const char* p = leaf ? packet_base + std::size_t(ref >> 6) * sizeof(Packet)
                             : node_base + std::size_t(ref >> 4) * sizeof(Node);
        for (int line = 0; line < 4; ++line) _mm_prefetch(p + 64 * line, _MM_HINT_T0);
    };
    // A stack entry is a child's entry distance and ref in one word, the distance's bits on
    // top: one store per push and one load per pop, and since entry distances are not negative
    // (they start at t_min >= 0), integer order is their order, so ordering children takes
    // integer min and max, which compile to conditional moves. (A negative t_min only makes
    // the order worse, not the result: the cull test below compares floats.)
    auto entry_key = [](float t, uint32_t ref) {
        return uint64_t(std::bit_cast<uint32_t>(t)) << 32 | ref;
    };
    std::array<uint64_t, max_stack> stack;
    int top = 0;
    uint32_t current = 0;  // The root: inner node 0.
    for (;;) {
        const uint32_t count = current & 15;
        if (count > 0) {
            const uint32_t first = current >> 4;
#ifdef __AVX2__
            // A leaf of two packets starts at a packet (add_leaf): all eight lanes at once.
            if (isa == NodeIsa::avx2 && count > 4) {
                if (test_lanes(first / 4, (1 << count) - 1, wide::F8{})) return best;
            } else
#endif
            {
                // The leaf's lanes, packet after packet, four bits each (count <= 8, so 12 bits).
                uint32_t lanes = ((1u << count) - 1) << (first % 4);
                const uint32_t last = (first + count - 1) / 4;
                for (uint32_t p = first / 4; p <= last; ++p, lanes >>= 4)
                    if (test_lanes(p, int(lanes & 15), wide::F4{})) return best;
            }
        } else {
            const Node& node = nodes_[current >> 4];
            alignas(32) float entry[width];
            unsigned mask;
#ifdef __AVX2__
            if constexpr (isa == NodeIsa::avx2)
                mask = unsigned(wide::slab8_avx2(node, r, ray.t_min, t_cull, entry));
            else
#endif
                mask = unsigned(wide::slab8_sse(node, r, ray.t_min, t_cull, entry));
            mask &= node.used;
            if (mask) {
                // One child entered: go on with it, the stack untouched (the common case).
                int k = __builtin_ctz(mask);
                mask &= mask - 1;
                current = node.ref[k];
                prefetch(current);
                if (mask) {
                    // More: push them all with the first, order that run far to near, and go
                    // on with the nearest. An any-hit query goes on with the farthest instead,
                    // the rest unordered: it stops at the first hit, and a shadow ray leaves
                    // a surface, so the boxes it starts in hold that surface and its
                    // neighbours, which rarely block it (shadow rays 3-15% faster on the
                    // sample models). Every child entered is fetched while the next is
                    // processed: large scenes wait on memory more than they compute.
                    const int base = top;
                    uint64_t next = entry_key(entry[k], current);
                    for (; mask; mask &= mask - 1) {
                        k = __builtin_ctz(mask);
                        const uint32_t ref = node.ref[k];
                        prefetch(ref);
                        const uint64_t other = entry_key(entry[k], ref);
                        if constexpr (any_hit) {
                            stack[top++] = std::min(next, other);
                            next = std::max(next, other);
                        } else {
                            stack[top++] = std::max(next, other);
                            next = std::min(next, other);
                        }
                    }
                    current = uint32_t(next);
                    if (!any_hit && top - base > 1) {
                        // Insertion sort of the few pushed, farthest at the bottom.
                        for (int i = base + 1; i < top; ++i) {
                            const uint64_t key = stack[i];
                            int j = i;
                            for (; j > base && stack[j - 1] < key; --j) stack[j] = stack[j - 1];
                            stack[j] = key;
                        }
                    }
                }
                continue;
            }
        }
        // Pop until an entry that the (possibly shortened) ray still reaches.
        uint64_t key;
        do {
            if (top == 0) return best;
            key = stack[--top];
        } while (std::bit_cast<float>(uint32_t(key >> 32)) > t_cull);
        current = uint32_t(key);
    }
}

template <bool any_hit>
std::optional<Hit> WideBvh::dispatch(const Ray& ray) const {
#ifdef __AVX2__
    if (isa_ == NodeIsa::avx2) return traverse<any_hit, NodeIsa::avx2>(ray);
#endif
    return traverse<any_hit, NodeIsa::sse>(ray);
}

std::optional<Hit> WideBvh::intersect(const Ray& ray) const {
    return dispatch<false>(ray);
}

bool WideBvh::occluded(const Ray& ray) const {
    return dispatch<true>(ray).has_value();
}

std::size_t WideBvh::memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + packets_.capacity() * sizeof(Packet);
}

}  // namespace glint
