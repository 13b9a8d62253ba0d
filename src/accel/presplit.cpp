#include "accel/presplit.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "base/parallel_for.h"

namespace glint {
namespace {

// The finest halving of the scene's box a split may use: 2^-24 of it is below a float's
// resolution of the box anyway.
constexpr int max_level = 24;
// One triangle may be cut into at most this many more pieces, so that one huge triangle cannot
// take the whole budget of a small scene.
constexpr uint32_t max_splits = 255;
constexpr std::size_t chunk_size = 65536;

/// A plane x[axis] = position, the (odd) multiple of 2^-level of the scene's extent along axis.
struct SplitPlane {
    int axis = -1;
    int level = max_level + 1;
    float position = 0.0f;
};

float extent_of(const Aabb& box, int axis) {
    return box.hi[axis] - box.lo[axis];
}

/// The coarsest halving plane of the scene's box that cuts `box` strictly inside, on any axis
/// (the longer side of the box on a tie): the plane a top-down build is the likeliest to split
/// the scene at, so pieces cut there are the likeliest to part company.
SplitPlane coarsest_plane(const Aabb& box, const Aabb& scene) {
    SplitPlane best;
    for (int a = 0; a < 3; ++a) {
        const double extent = double(scene.hi[a]) - double(scene.lo[a]);
        if (!(extent > 0.0)) continue;
        const double lo = (double(box.lo[a]) - scene.lo[a]) / extent;
        const double hi = (double(box.hi[a]) - scene.lo[a]) / extent;
        for (int level = 1; level <= max_level; ++level) {
            const double scale = std::ldexp(1.0, level);
            const double m = std::floor(lo * scale) + 1.0;  // The first multiple above lo.
            if (!(m < hi * scale)) continue;
            const float position = float(scene.lo[a] + m / scale * extent);
            const bool coarser =
                level < best.level ||
                (level == best.level && extent_of(box, a) > extent_of(box, best.axis));
            if (position > box.lo[a] && position < box.hi[a] && coarser)
                best = {a, level, position};
            break;
        }
    }
    return best;
}

/// The half area a triangle's boxes would shrink to, cut into infinitely many pieces: its
/// projected areas on the three axis planes.
float ideal_half_area(const Triangle& t) {
    const glm::vec3 n = glm::cross(t.p1 - t.p0, t.p2 - t.p0);
    return 0.5f * (std::abs(n.x) + std::abs(n.y) + std::abs(n.z));
}

/// How much splitting the triangle would pay: Karras and Aila's priority, the area its box
/// wastes, weighted by the coarseness of the plane that would cut it first; 0 when none can.
float split_priority(const Triangle& t, const Aabb& box, const Aabb& scene) {
    const SplitPlane plane = coarsest_plane(box, scene);
    const float waste = box.half_area() - ideal_half_area(t);
    if (plane.axis < 0 || !(waste > 0.0f)) return 0.0f;
    return std::cbrt(std::ldexp(waste, -plane.level));
}

Aabb intersection(const Aabb& a, const Aabb& b) {
    return {glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
}

/// The boxes of the parts of triangle t on either side of the plane: its corners on each side,
/// and the points where its edges cross. A crossing's other coordinates are padded outwards by
/// 2^-20 of the edge's corners' magnitudes, more than the 8 units of rounding their computation
/// can err by, so the true crossing is always inside both boxes.
void clip(const Triangle& t, const SplitPlane& plane, Aabb& below, Aabb& above) {
    const int a = plane.axis;
    const float s = plane.position;
    const glm::vec3 corners[3] = {t.p0, t.p1, t.p2};
    for (int i = 0; i < 3; ++i) {
        const glm::vec3& p = corners[i];
        const glm::vec3& q = corners[(i + 1) % 3];
        if (p[a] <= s) below.extend(p);
        if (p[a] >= s) above.extend(p);
        if ((p[a] < s && q[a] > s) || (p[a] > s && q[a] < s)) {
            const float f = (s - p[a]) / (q[a] - p[a]);
            glm::vec3 c_lo, c_hi;
            for (int k = 0; k < 3; ++k) {
                const float c = k == a ? s : p[k] + (q[k] - p[k]) * f;
                const float pad = k == a ? 0.0f : std::ldexp(std::abs(p[k]) + std::abs(q[k]), -20);
                c_lo[k] = c - pad;
                c_hi[k] = c + pad;
            }
            for (Aabb* side : {&below, &above}) {
                side->extend(c_lo);
                side->extend(c_hi);
            }
        }
    }
}

/// Cuts the part of t in `box` into up to splits + 1 pieces, coarsest plane first, sharing the
/// splits left between the two sides by the areas of their boxes.
void split_piece(const Triangle& t, const Aabb& box, uint32_t splits, const Aabb& scene,
                 uint32_t prim, std::vector<TrianglePiece>& out) {
    const SplitPlane plane = splits > 0 ? coarsest_plane(box, scene) : SplitPlane{};
    if (plane.axis < 0) {
        out.push_back({box, prim});
        return;
    }
    Aabb below, above;
    clip(t, plane, below, above);
    below = intersection(below, box);
    above = intersection(above, box);
    // One side empty: the other holds all of the box's part of t. Both empty can only mean
    // that t misses the box, but the box is kept rather than trust that.
    if (below.empty() && above.empty()) {
        out.push_back({box, prim});
        return;
    }
    if (below.empty() || above.empty()) {
        split_piece(t, below.empty() ? above : below, splits - 1, scene, prim, out);
        return;
    }
    const uint32_t rest = splits - 1;
    const float wb = below.half_area(), wa = above.half_area();
    const uint32_t to_below =
        wb + wa > 0.0f ? std::min(rest, uint32_t(float(rest) * wb / (wb + wa) + 0.5f)) : rest / 2;
    split_piece(t, below, to_below, scene, prim, out);
    split_piece(t, above, rest - to_below, scene, prim, out);
}

}  // namespace

std::vector<TrianglePiece> presplit_triangles(std::span<const Triangle> triangles, float budget,
                                              int threads) {
    const std::size_t n = triangles.size();
    const std::size_t chunks = (n + chunk_size - 1) / chunk_size;
    // The scene's box, of the finite triangles, by chunks merged in order.
    std::vector<Aabb> chunk_boxes(chunks);
    std::vector<char> finite(n);
    parallel_for_chunks(n, chunk_size, threads, [&](std::size_t begin, std::size_t end) {
        Aabb& box = chunk_boxes[begin / chunk_size];
        for (std::size_t i = begin; i < end; ++i) {
            const Triangle& t = triangles[i];
            // NaN or infinite corners can never be hit; keep them out.
            finite[i] = is_finite(t);
            if (finite[i]) box.extend(bounds_of(t));
        }
    });
    Aabb scene;
    for (const Aabb& b : chunk_boxes) scene.extend(b);

    // Each triangle's share of the budget: floor(priority * scale), capped, with the largest
    // scale that spends no more than the budget (Karras and Aila's search), found by bisection.
    // Counts are integers, so the result does not depend on how the sums are split up.
    std::vector<float> priority;
    auto share = [&](std::size_t i, double scale) {
        if (priority.empty()) return 0u;
        return uint32_t(std::min(double(max_splits), std::floor(double(priority[i]) * scale)));
    };
    double scale = 0.0;
    const std::size_t target = std::size_t(double(budget) * double(n));
    if (target > 0) {
        priority.assign(n, 0.0f);
        std::vector<float> chunk_max(chunks, 0.0f);
        parallel_for_chunks(n, chunk_size, threads, [&](std::size_t begin, std::size_t end) {
            float most = 0.0f;
            for (std::size_t i = begin; i < end; ++i) {
                if (!finite[i]) continue;
                priority[i] = split_priority(triangles[i], bounds_of(triangles[i]), scene);
                most = std::max(most, priority[i]);
            }
            chunk_max[begin / chunk_size] = most;
        });
        const float most = *std::max_element(chunk_max.begin(), chunk_max.end());
        std::vector<std::size_t> chunk_spent(chunks);
        auto spent = [&](double at) {
            parallel_for_chunks(n, chunk_size, threads, [&](std::size_t begin, std::size_t end) {
                std::size_t sum = 0;
                for (std::size_t i = begin; i < end; ++i) sum += share(i, at);
                chunk_spent[begin / chunk_size] = sum;
            });
            std::size_t sum = 0;
            for (std::size_t c : chunk_spent) sum += c;
            return sum;
        };
        double lo = 0.0;
        if (most > 0.0f) {
            // At scale lo no more than the budget is spent (at 1 / most, at most one split per
            // triangle with the highest priority); at hi, more is, unless every share is capped.
            double hi = 1.0 / double(most);
            for (int i = 0; i < 64 && spent(hi) <= target; ++i) lo = hi, hi *= 2.0;
            for (int i = 0; i < 32; ++i) {
                const double mid = 0.5 * (lo + hi);
                (spent(mid) <= target ? lo : hi) = mid;
            }
        }
        scale = lo;
    }

    // Each chunk's pieces, triangle after triangle, then all chunks' in order.
    std::vector<std::vector<TrianglePiece>> chunk_pieces(chunks);
    parallel_for_chunks(n, chunk_size, threads, [&](std::size_t begin, std::size_t end) {
        std::vector<TrianglePiece>& out = chunk_pieces[begin / chunk_size];
        out.reserve(end - begin);
        for (std::size_t i = begin; i < end; ++i)
            if (finite[i])
                split_piece(triangles[i], bounds_of(triangles[i]), share(i, scale), scene,
                            uint32_t(i), out);
    });
    std::vector<std::size_t> offset(chunks + 1, 0);
    for (std::size_t c = 0; c < chunks; ++c) offset[c + 1] = offset[c] + chunk_pieces[c].size();
    std::vector<TrianglePiece> pieces(offset[chunks]);
    parallel_for_index(int(chunks), threads, [&](int c) {
        std::copy(chunk_pieces[c].begin(), chunk_pieces[c].end(),
                  pieces.begin() + std::ptrdiff_t(offset[c]));
    });
    return pieces;
}

}  // namespace glint
