#include "render/pixel_accumulator.h"

#include <glm/common.hpp>
#include <limits>

namespace glint {

void PixelAccumulator::add(const glm::vec3& radiance, float coverage, const glm::vec3& albedo,
                           float weight) {
    ++taken_;
    ++kept_;
    sum_ += weight * radiance;
    albedo_sum_ += weight * albedo;
    coverage_sum_ += weight * coverage;
    weight_sum_ += weight;
    plain_sum_ += radiance;
    plain_albedo_sum_ += albedo;
    plain_coverage_sum_ += coverage;

    // Welford (1962) for the means and second moments, with the co-moment update of
    // Bennett et al. (2009): each step uses the old mean on one side and the new on the other.
    const glm::dvec4 a = double(weight) * glm::dvec4(glm::dvec3(radiance), luminance(radiance));
    const double b = weight;
    const double n = kept_;
    const glm::dvec4 da = a - mean_a_;
    const double db = b - mean_b_;
    mean_a_ += da / n;
    mean_b_ += db / n;
    m2_a_ += da * (a - mean_a_);
    m2_b_ += db * (b - mean_b_);
    c_ab_ += da * (b - mean_b_);
}

glm::vec3 PixelAccumulator::mean() const {
    if (kept_ == 0) return glm::vec3(0.0f);
    return weighted() ? sum_ / weight_sum_ : plain_sum_ / float(kept_);
}

float PixelAccumulator::coverage() const {
    if (kept_ == 0) return 0.0f;
    return weighted() ? coverage_sum_ / weight_sum_ : plain_coverage_sum_ / float(kept_);
}

glm::vec3 PixelAccumulator::albedo() const {
    if (kept_ == 0) return glm::vec3(0.0f);
    return weighted() ? albedo_sum_ / weight_sum_ : plain_albedo_sum_ / float(kept_);
}

glm::dvec4 PixelAccumulator::variance_of_mean() const {
    if (kept_ < 2) return glm::dvec4(std::numeric_limits<double>::infinity());
    const double n = kept_;
    const glm::dvec4 var_a = m2_a_ / (n - 1.0);
    if (!(mean_b_ > 0.0)) return var_a / n;
    // The ratio R = mean(a) / mean(b): Var(R) ~ Var(a - R b) / (n mean(b)^2). With every weight 1,
    // Var(b) and Cov(a, b) are exactly 0 and this is the plain Var(a) / n.
    const glm::dvec4 r = mean_a_ / mean_b_;
    const glm::dvec4 var = var_a - 2.0 * r * (c_ab_ / (n - 1.0)) + r * r * (m2_b_ / (n - 1.0));
    return glm::max(var, glm::dvec4(0.0)) / (n * mean_b_ * mean_b_);
}

double PixelAccumulator::mean_luminance() const {
    if (kept_ == 0) return 0.0;
    return mean_b_ > 0.0 ? mean_a_.w / mean_b_ : double(luminance(mean()));
}

}  // namespace glint
