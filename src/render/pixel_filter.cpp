#include "render/pixel_filter.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

constexpr float mitchell_b = 1.0f / 3.0f, mitchell_c = 1.0f / 3.0f;
/// Table resolution over the half axis: fine enough that the tabulated density is within about
/// 0.1 % of |f| everywhere, which no image can show.
constexpr int table_size = 1024;

float gaussian(float x, float sigma) {
    return std::exp(-x * x / (2.0f * sigma * sigma));
}

/// Mitchell and Netravali (1988), support [-2, 2].
float mitchell(float x) {
    constexpr float b = mitchell_b, c = mitchell_c;
    x = std::abs(x);
    if (x < 1.0f)
        return ((12 - 9 * b - 6 * c) * x * x * x + (-18 + 12 * b + 6 * c) * x * x + (6 - 2 * b)) /
               6.0f;
    if (x < 2.0f)
        return ((-b - 6 * c) * x * x * x + (6 * b + 30 * c) * x * x + (-12 * b - 48 * c) * x +
                (8 * b + 24 * c)) /
               6.0f;
    return 0.0f;
}

}  // namespace

float default_filter_radius(FilterKind kind) {
    switch (kind) {
        case FilterKind::gaussian:
            return 1.5f;
        case FilterKind::mitchell:
            return 2.0f;
        case FilterKind::box:
            break;
    }
    return 0.5f;
}

bool parse_filter(std::string_view name, FilterKind& out) {
    if (name == "box")
        out = FilterKind::box;
    else if (name == "gaussian")
        out = FilterKind::gaussian;
    else if (name == "mitchell")
        out = FilterKind::mitchell;
    else
        return false;
    return true;
}

PixelFilter::PixelFilter(FilterKind kind, float radius)
    : kind_(kind), radius_(radius > 0.0f ? radius : default_filter_radius(kind)) {
    if (kind_ == FilterKind::box) return;  // Uniform: sampled directly, no table.
    // Piecewise-constant density over table_size bins, each with the mass of |f| over the bin
    // (trapezoid rule on 8 sub-steps), accumulated into a normalised CDF.
    const float h = radius_ / table_size;
    cdf_.resize(table_size + 1, 0.0f);
    double total = 0.0;
    for (int i = 0; i < table_size; ++i) {
        constexpr int steps = 8;
        double mass = 0.0;
        for (int k = 0; k < steps; ++k) {
            const float x0 = (i + float(k) / steps) * h, x1 = (i + float(k + 1) / steps) * h;
            mass += 0.5 * (std::abs(eval(x0)) + std::abs(eval(x1))) * (h / steps);
        }
        total += mass;
        cdf_[i + 1] = float(total);
    }
    for (float& c : cdf_) c = float(c / total);
    cdf_.back() = 1.0f;
}

float PixelFilter::eval(float x) const {
    if (std::abs(x) > radius_) return 0.0f;
    switch (kind_) {
        case FilterKind::gaussian: {
            // Shifted down by its value at the radius so that it reaches 0 there, as pbrt does.
            const float sigma = radius_ / 3.0f;
            return std::max(0.0f, gaussian(x, sigma) - gaussian(radius_, sigma));
        }
        case FilterKind::mitchell:
            return mitchell(2.0f * x / radius_);
        case FilterKind::box:
            break;
    }
    return 1.0f;
}

float PixelFilter::sample_half_axis(float t) const {
    // The first bin whose CDF exceeds t, then linear inside it (uniform density per bin).
    const auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), t);
    const int i = int(std::min(it, cdf_.end() - 1) - cdf_.begin()) - 1;
    const float lo = cdf_[i], hi = cdf_[i + 1];
    const float frac = hi > lo ? (t - lo) / (hi - lo) : 0.0f;
    return (float(i) + std::clamp(frac, 0.0f, 1.0f)) * (radius_ / table_size);
}

FilterSample PixelFilter::sample(glm::vec2 u) const {
    if (kind_ == FilterKind::box) {
        // The default radius keeps the sampler's offsets exactly; others stretch them about the
        // centre.
        if (radius_ == 0.5f) return {u, 1.0f};
        return {glm::vec2(0.5f) + (2.0f * u - 1.0f) * radius_, 1.0f};
    }
    FilterSample s;
    for (int axis = 0; axis < 2; ++axis) {
        // Fold u about 0.5 so the two halves mirror each other exactly and 0.5 maps to 0.
        const float d = u[axis] - 0.5f;
        const float x = std::copysign(sample_half_axis(2.0f * std::abs(d)), d);
        s.offset[axis] = 0.5f + x;
        if (eval(x) < 0.0f) s.weight = -s.weight;
    }
    return s;
}

}  // namespace glint
