#include "accel/wide_bvh.h"

#include <immintrin.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace glint {
namespace {

constexpr float inf = std::numeric_limits<float>::infinity();
constexpr int max_stack = 256;

/// Marks an empty child slot. No box is missed by every ray (an inverted box has entry -inf and
/// exit +inf; a box at infinity is entered by rays with t_max = inf), so traversal skips the
/// slot by its child index instead.
constexpr uint32_t empty_slot = ~0u;

void clear_slot(WideBvh::Node& node, int k) {
    for (int a = 0; a < 3; ++a) {
        node.lo[a][k] = inf;
        node.hi[a][k] = inf;
    }
    node.child[k] = empty_slot;
    node.count[k] = 0;
}

/// Collapses the binary tree: repeatedly replace the inner child of largest surface area by its
/// two children, until a node has four children or only leaves (the usual greedy SAH collapse).
class Collapser {
  public:
    Collapser(const Bvh& bvh, std::span<const Triangle> triangles,
              std::vector<WideBvh::Node>& nodes, std::vector<WideBvh::Packet>& packets)
        : bin_(bvh.nodes()),
          ids_(bvh.prim_ids()),
          triangles_(triangles),
          nodes_(nodes),
          packets_(packets) {}

    void run() {
        if (bin_.empty()) return;
        if (bin_[0].is_leaf()) {
            // A single leaf: one wide node with it in slot 0.
            nodes_.emplace_back();
            for (int k = 0; k < 4; ++k) clear_slot(nodes_[0], k);
            set_child(0, 0, 0);
            return;
        }
        nodes_.emplace_back();
        build(0, 0);
    }

  private:
    void build(uint32_t bin_index, uint32_t wide_index) {
        std::array<uint32_t, 4> kids{bin_[bin_index].first, bin_[bin_index].first + 1};
        int n = 2;
        while (n < 4) {
            int best = -1;
            float best_area = -1.0f;
            for (int k = 0; k < n; ++k)
                if (!bin_[kids[k]].is_leaf() && bin_[kids[k]].bounds.half_area() > best_area) {
                    best_area = bin_[kids[k]].bounds.half_area();
                    best = k;
                }
            if (best < 0) break;
            const uint32_t split = kids[best];
            kids[best] = bin_[split].first;
            kids[n++] = bin_[split].first + 1;
        }
        for (int k = 0; k < 4; ++k) clear_slot(nodes_[wide_index], k);
        for (int k = 0; k < n; ++k) set_child(wide_index, k, kids[k]);
    }

    void set_child(uint32_t wide_index, int k, uint32_t bin_index) {
        const Bvh::Node& b = bin_[bin_index];
        for (int a = 0; a < 3; ++a) {
            nodes_[wide_index].lo[a][k] = b.bounds.lo[a];
            nodes_[wide_index].hi[a][k] = b.bounds.hi[a];
        }
        if (b.is_leaf()) {
            nodes_[wide_index].child[k] = uint32_t(packets_.size());
            nodes_[wide_index].count[k] = add_packets(b.first, b.count);
        } else {
            const uint32_t child = uint32_t(nodes_.size());
            nodes_.emplace_back();  // May reallocate: index, never hold references across it.
            nodes_[wide_index].child[k] = child;
            nodes_[wide_index].count[k] = 0;
            build(bin_index, child);
        }
    }

    uint32_t add_packets(uint32_t first, uint32_t count) {
        const uint32_t packets = (count + 3) / 4;
        for (uint32_t p = 0; p < packets; ++p) {
            WideBvh::Packet packet{};
            for (int lane = 0; lane < 4; ++lane) {
                const uint32_t i = first + std::min(p * 4 + lane, count - 1);
                // Repeat the last triangle in unused lanes: it can only give a hit the lane
                // before it already gives, with the same id.
                const PreparedTriangle t = prepare(triangles_[ids_[i]]);
                const glm::vec3 corners[3] = {t.p0, t.p1, t.p2};
                for (int c = 0; c < 3; ++c)
                    for (int a = 0; a < 3; ++a) packet.p[c][a][lane] = corners[c][a];
                for (int a = 0; a < 3; ++a) packet.n[a][lane] = t.n[a];
                packet.prim[lane] = ids_[i];
            }
            packets_.push_back(packet);
        }
        return packets;
    }

    const std::vector<Bvh::Node>& bin_;
    const std::vector<uint32_t>& ids_;
    std::span<const Triangle> triangles_;
    std::vector<WideBvh::Node>& nodes_;
    std::vector<WideBvh::Packet>& packets_;
};

/// Per-ray constants broadcast to SSE lanes.
struct SimdRay {
    __m128 origin[3], inv_dir[3], dir[3];
    __m128 shear_x, shear_y, shear_z;
    int kx, ky, kz;
};

/// The slab test of geometry/aabb.h for four boxes. Operand order matters: SSE min/max return
/// their second operand when either is NaN, which is how a NaN bound (a ray in a slab's plane)
/// is ignored exactly as the scalar test ignores it.
inline int slab4(const WideBvh::Node& node, const SimdRay& r, __m128 t_min, __m128 t_max,
                 __m128& enter) {
    const __m128 widen = _mm_set1_ps(1.0f + 2.0f * 3.0f * std::numeric_limits<float>::epsilon());
    __m128 lo_t = t_min, hi_t = t_max;
    for (int a = 0; a < 3; ++a) {
        const __m128 t0 =
            _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.lo[a]), r.origin[a]), r.inv_dir[a]);
        const __m128 t1 =
            _mm_mul_ps(_mm_sub_ps(_mm_load_ps(node.hi[a]), r.origin[a]), r.inv_dir[a]);
        const __m128 near = _mm_min_ps(t1, t0);
        const __m128 far = _mm_mul_ps(_mm_max_ps(t0, t1), widen);
        lo_t = _mm_max_ps(near, lo_t);
        hi_t = _mm_min_ps(far, hi_t);
    }
    enter = lo_t;
    return _mm_movemask_ps(_mm_cmple_ps(lo_t, hi_t));
}

/// intersect() of geometry/triangle.cpp on four triangles: the same operations in the same
/// order, so each lane's result equals the scalar one bit for bit. Returns the lanes that hit,
/// with their t, u, v.
inline int intersect4(const WideBvh::Packet& pk, const SimdRay& r, __m128 t_min, __m128 t_max,
                      __m128& t_out, __m128& u_out, __m128& v_out) {
    __m128 x[3], y[3], rel[3][3];
    for (int c = 0; c < 3; ++c) {
        for (int a = 0; a < 3; ++a) rel[c][a] = _mm_sub_ps(_mm_load_ps(pk.p[c][a]), r.origin[a]);
        x[c] = _mm_add_ps(rel[c][r.kx], _mm_mul_ps(r.shear_x, rel[c][r.kz]));
        y[c] = _mm_add_ps(rel[c][r.ky], _mm_mul_ps(r.shear_y, rel[c][r.kz]));
    }
    const __m128 e0 = _mm_sub_ps(_mm_mul_ps(x[1], y[2]), _mm_mul_ps(y[1], x[2]));
    const __m128 e1 = _mm_sub_ps(_mm_mul_ps(x[2], y[0]), _mm_mul_ps(y[2], x[0]));
    const __m128 e2 = _mm_sub_ps(_mm_mul_ps(x[0], y[1]), _mm_mul_ps(y[0], x[1]));
    const __m128 zero = _mm_setzero_ps();
    const __m128 pos = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(e0, zero), _mm_cmpge_ps(e1, zero)),
                                  _mm_cmpge_ps(e2, zero));
    const __m128 neg = _mm_and_ps(_mm_and_ps(_mm_cmple_ps(e0, zero), _mm_cmple_ps(e1, zero)),
                                  _mm_cmple_ps(e2, zero));
    const __m128 sum = _mm_add_ps(_mm_add_ps(e0, e1), e2);
    __m128 mask = _mm_and_ps(_mm_or_ps(pos, neg), _mm_cmpneq_ps(sum, zero));
    if (_mm_movemask_ps(mask) == 0) return 0;

    auto dot = [](const __m128 a[3], const float(*n)[4]) {
        return _mm_add_ps(
            _mm_add_ps(_mm_mul_ps(a[0], _mm_load_ps(n[0])), _mm_mul_ps(a[1], _mm_load_ps(n[1]))),
            _mm_mul_ps(a[2], _mm_load_ps(n[2])));
    };
    // The two forms of t and the choice between them, as in the scalar code.
    const __m128 z0 = _mm_mul_ps(r.shear_z, rel[0][r.kz]);
    const __m128 z1 = _mm_mul_ps(r.shear_z, rel[1][r.kz]);
    const __m128 z2 = _mm_mul_ps(r.shear_z, rel[2][r.kz]);
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), sum);
    const __m128 t_bary = _mm_mul_ps(
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(e0, z0), _mm_mul_ps(e1, z1)), _mm_mul_ps(e2, z2)), inv);
    const __m128 t_plane = _mm_div_ps(dot(rel[0], pk.n), dot(r.dir, pk.n));
    const __m128 z_lo = _mm_min_ps(_mm_min_ps(z0, z1), z2);
    const __m128 z_hi = _mm_max_ps(_mm_max_ps(z0, z1), z2);
    const __m128 plane_ok = _mm_and_ps(_mm_cmpge_ps(t_plane, z_lo), _mm_cmple_ps(t_plane, z_hi));
    const __m128 t = _mm_or_ps(_mm_and_ps(plane_ok, t_plane), _mm_andnot_ps(plane_ok, t_bary));
    mask = _mm_and_ps(mask, _mm_and_ps(_mm_cmpge_ps(t, t_min), _mm_cmple_ps(t, t_max)));
    t_out = t;
    u_out = _mm_mul_ps(e1, inv);
    v_out = _mm_mul_ps(e2, inv);
    return _mm_movemask_ps(mask);
}

}  // namespace

WideBvh::WideBvh(std::span<const Triangle> triangles, const BvhOptions& options) {
    // Leaves are priced in packets of four by the SAH, and never hold more than two packets.
    BvhOptions binary = options;
    binary.packet_size = 4;
    binary.max_leaf_size = 8;
    const Bvh bvh(triangles, binary);
    nodes_.reserve(bvh.nodes().size() / 2 + 1);
    packets_.reserve(triangles.size() / 3 + 1);
    Collapser(bvh, triangles, nodes_, packets_).run();
}

std::size_t WideBvh::estimated_build_bytes(std::size_t n) {
    return Bvh::estimated_build_bytes(n) + n * (sizeof(Packet) / 2 + sizeof(Node) / 2);
}

template <bool any_hit>
std::optional<Hit> WideBvh::traverse(const Ray& ray) const {
    std::optional<Hit> best;
    const glm::vec3 sum = ray.origin + ray.dir;
    if (nodes_.empty() || !std::isfinite(sum.x + sum.y + sum.z) || !(ray.t_min <= ray.t_max))
        return best;
    const RayFrame frame = make_ray_frame(ray);
    const glm::vec3 inv_dir = inverse_direction(ray.dir);
    SimdRay r;
    for (int a = 0; a < 3; ++a) {
        r.origin[a] = _mm_set1_ps(ray.origin[a]);
        r.inv_dir[a] = _mm_set1_ps(inv_dir[a]);
        r.dir[a] = _mm_set1_ps(ray.dir[a]);
    }
    r.shear_x = _mm_set1_ps(frame.shear_x);
    r.shear_y = _mm_set1_ps(frame.shear_y);
    r.shear_z = _mm_set1_ps(frame.shear_z);
    r.kx = frame.kx, r.ky = frame.ky, r.kz = frame.kz;
    const __m128 t_min = _mm_set1_ps(ray.t_min);
    float t_max = ray.t_max;

    struct Entry {
        uint32_t index, count;  ///< count > 0: a leaf's packets.
        float t;
    };
    std::array<Entry, max_stack> stack;
    int top = 0;
    stack[top++] = {0, 0, ray.t_min};
    while (top > 0) {
        const Entry e = stack[--top];
        if (e.t > t_max) continue;
        if (e.count > 0) {
            for (uint32_t p = e.index; p < e.index + e.count; ++p) {
                __m128 t, u, v;
                int hits = intersect4(packets_[p], r, t_min, _mm_set1_ps(t_max), t, u, v);
                if (!hits) continue;
                alignas(16) float ts[4], us[4], vs[4];
                _mm_store_ps(ts, t);
                _mm_store_ps(us, u);
                _mm_store_ps(vs, v);
                for (int lane = 0; lane < 4; ++lane)
                    if ((hits >> lane & 1) && ts[lane] <= t_max) {
                        best = Hit{ts[lane], us[lane], vs[lane], packets_[p].prim[lane]};
                        if constexpr (any_hit) return best;
                        t_max = ts[lane];
                    }
            }
            continue;
        }
        const Node& node = nodes_[e.index];
        __m128 enter;
        const int mask = slab4(node, r, t_min, _mm_set1_ps(t_max), enter);
        if (!mask) continue;
        alignas(16) float entry[4];
        _mm_store_ps(entry, enter);
        // Push the children far to near so that the nearest is popped first.
        Entry kids[4];
        int n = 0;
        for (int k = 0; k < 4; ++k)
            if ((mask >> k & 1) && node.child[k] != empty_slot) {
                Entry kid{node.child[k], node.count[k], entry[k]};
                int j = n++;
                while (j > 0 && kids[j - 1].t < kid.t) {
                    kids[j] = kids[j - 1];
                    --j;
                }
                kids[j] = kid;
            }
        for (int k = 0; k < n; ++k) stack[top++] = kids[k];
    }
    return best;
}

std::optional<Hit> WideBvh::intersect(const Ray& ray) const {
    return traverse<false>(ray);
}

bool WideBvh::occluded(const Ray& ray) const {
    return traverse<true>(ray).has_value();
}

std::size_t WideBvh::memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + packets_.capacity() * sizeof(Packet);
}

}  // namespace glint
