#include "accel/sequence_bvh.h"

namespace glint {

const WideBvh& SequenceBvh::update(std::span<const Triangle> triangles) {
    if (bvh_ && mode_ != BvhUpdate::rebuild && triangles.size() == triangles_) {
        bvh_->refit(triangles, options_.threads);
        ++refits_;
        if (mode_ == BvhUpdate::refit || bvh_->surface_cost() <= max_refit_cost * built_cost_)
            return *bvh_;
    }
    bvh_.reset();  // Before the build, so that two trees never live at once.
    bvh_.emplace(triangles, options_);
    triangles_ = triangles.size();
    built_cost_ = bvh_->surface_cost();
    ++builds_;
    return *bvh_;
}

}  // namespace glint
