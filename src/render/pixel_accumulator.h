#pragma once

#include <cstdint>
#include <glm/ext/vector_double4.hpp>
#include <glm/vec3.hpp>

#include "image/luminance.h"

namespace glint {

/// One pixel's running estimate. The mean is Σ w·L / Σ w over the kept samples, summed in float
/// in sample order (so a box-filtered pixel has exactly the bits of a plain average); w is the
/// reconstruction filter's sample weight (1 for box, ±1 for Mitchell). The variance of that mean
/// comes from Welford's online moments of a = w·(R, G, B, Y) and b = w, in double so that a
/// million nearly equal samples do not cancel to noise.
class PixelAccumulator {
  public:
    /// Adds one finite sample: its radiance, coverage (0 or 1), first-hit albedo and weight.
    void add(const glm::vec3& radiance, float coverage, const glm::vec3& albedo, float weight);
    /// Counts a sample whose radiance was NaN or infinite; it is left out of every estimate.
    void drop() { ++taken_; }

    uint32_t taken() const { return taken_; }  ///< Samples taken, dropped ones included.
    uint32_t kept() const { return kept_; }    ///< Samples in the estimate.
    glm::vec3 mean() const;                    ///< The radiance estimate (0 with no samples).
    float coverage() const;                    ///< Weighted fraction of samples that hit.
    glm::vec3 albedo() const;                  ///< Weighted mean first-hit albedo.
    /// Estimated variance of mean() for R, G, B and luminance: the unbiased sample variance over
    /// the number of samples (for signed weights, the delta-method variance of the ratio
    /// Σ w·L / Σ w). +inf while fewer than 2 samples are kept: it is unknown, not zero.
    glm::dvec4 variance_of_mean() const;
    /// Luminance of the estimate, in double, for convergence tests.
    double mean_luminance() const;

  private:
    /// True when the weighted sums can be normalised; signed weights may sum to <= 0 at very
    /// low sample counts, and the estimate then falls back to the unweighted average.
    bool weighted() const { return weight_sum_ > 0.0f; }

    glm::vec3 sum_{0.0f}, albedo_sum_{0.0f};  // Weighted by w.
    float coverage_sum_ = 0.0f, weight_sum_ = 0.0f;
    glm::vec3 plain_sum_{0.0f}, plain_albedo_sum_{0.0f};  // Unweighted, for the fallback.
    float plain_coverage_sum_ = 0.0f;
    uint32_t taken_ = 0, kept_ = 0;
    glm::dvec4 mean_a_{0.0}, m2_a_{0.0}, c_ab_{0.0};  // Welford: means, M2, co-moment with b.
    double mean_b_ = 0.0, m2_b_ = 0.0;
};

}  // namespace glint
