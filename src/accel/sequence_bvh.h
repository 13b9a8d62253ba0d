#pragma once

#include <optional>
#include <span>

#include "accel/wide_bvh.h"

namespace glint {

/// How a sequence's BVH follows the animation from frame to frame. Every choice gives the same
/// hits, so the same image: only the time spent differs.
enum class BvhUpdate {
    automatic,  ///< Refit while the tree stays close to a build's cost, else rebuild.
    refit,      ///< Build once, then refit every frame.
    rebuild,    ///< Build every frame.
};

/// The BVH of an animation's frames: built for the first pose, then refitted (the triangles
/// keep their number and order from pose to pose) or rebuilt for each next one.
class SequenceBvh {
  public:
    /// A refit whose surface_cost() grows past this many times the last build's is rebuilt.
    static constexpr double max_refit_cost = 1.3;

    SequenceBvh(const BvhOptions& options, BvhUpdate mode) : options_(options), mode_(mode) {}

    /// The tree for `triangles`, the next pose; valid until the next call.
    const WideBvh& update(std::span<const Triangle> triangles);

    int builds() const { return builds_; }
    int refits() const { return refits_; }

  private:
    BvhOptions options_;
    BvhUpdate mode_;
    std::optional<WideBvh> bvh_;
    std::size_t triangles_ = 0;
    double built_cost_ = 0.0;
    int builds_ = 0, refits_ = 0;
};

}  // namespace glint
