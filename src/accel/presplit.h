#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "geometry/aabb.h"
#include "geometry/triangle.h"

namespace glint {

/// A piece of a triangle for the BVH build: a box that holds part of it (all of it, for a
/// triangle that is not split). The pieces of one triangle together hold the whole triangle.
struct TrianglePiece {
    Aabb bounds;
    uint32_t prim;  ///< The triangle's index.
};

/// Pre-splitting (Karras and Aila, "Fast Parallel Construction of High-Quality Bounding Volume
/// Hierarchies", 2013): a long or slanted triangle's box is mostly empty space, which every ray
/// near it must enter, and no object split of the build can shrink it. Splitting such boxes
/// into pieces along the planes a build is likely to split at (the halvings of the scene's
/// box) lets the build put each piece where it belongs.
///
/// Returns the pieces of the finite triangles, triangle after triangle. Up to
/// `budget * triangles.size()` extra pieces are spent, on the triangles whose boxes exceed what
/// splitting could shrink them to by most, weighted towards the scene's coarser planes; with a
/// budget of 0 every triangle is one piece with its own box. The pieces' boxes are conservative: a
/// point of the triangle lies in the box of at least one of its pieces, whatever the rounding. The
/// result is the same for any thread count.
std::vector<TrianglePiece> presplit_triangles(std::span<const Triangle> triangles, float budget,
                                              int threads);

/// The most pieces presplit_triangles makes of n triangles with that budget.
inline std::size_t max_pieces(std::size_t n, float budget) {
    return std::size_t(double(n) * (1.0 + double(budget > 0.0f ? budget : 0.0f)));
}

}  // namespace glint
