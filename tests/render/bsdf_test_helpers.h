#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <glm/vec3.hpp>

#include "render/bsdf.h"
#include "render/rng.h"
#include "render/sampling.h"

namespace glint {

/// A unit direction at cos(theta) = cos_theta about +Z, at azimuth phi.
inline glm::vec3 direction(float cos_theta, float phi = 0.3f) {
    const float s = std::sqrt(1.0f - cos_theta * cos_theta);
    return {s * std::cos(phi), s * std::sin(phi), cos_theta};
}

/// Directional albedo two ways: by the BSDF's own importance sampling (mean of the weights) and
/// by uniform sphere sampling of eval(). They agree only if sample(), pdf() and eval() do.
struct Albedo {
    glm::vec3 sampled{0.0f}, uniform{0.0f};
    double pdf_integral = 0.0;  ///< Integral of pdf() over the sphere.
    /// The fraction of sample() calls that returned a direction: GGX lobes lose the microfacet
    /// reflections that point below the surface, and pdf() must integrate to exactly this.
    double accepted = 0.0;
};

inline Albedo albedo(const Bsdf& bsdf, int n = 400000) {
    Albedo a;
    Rng rng(7, 1, 2, 3);
    glm::dvec3 s(0.0), u(0.0);
    for (int i = 0; i < n; ++i) {
        if (auto bs = bsdf.sample(rng.next_float(), {rng.next_float(), rng.next_float()})) {
            s += glm::dvec3(bs->weight);
            a.accepted += 1.0 / n;
        }
        const glm::vec3 w = sample_uniform_sphere({rng.next_float(), rng.next_float()});
        u += glm::dvec3(bsdf.eval(w)) * (4.0 * M_PI);
        a.pdf_integral += double(bsdf.pdf(w)) * 4.0 * M_PI / n;
    }
    a.sampled = glm::vec3(s / double(n));
    a.uniform = glm::vec3(u / double(n));
    return a;
}

/// Asserts that sample(), pdf() and eval() agree (albedo() both ways, pdf() integrating to what
/// sample() accepts) and that no channel's sampled albedo exceeds `max_albedo`.
inline void expect_sampling_agrees(const Bsdf& bsdf, float max_albedo) {
    const Albedo a = albedo(bsdf);
    EXPECT_NEAR(a.pdf_integral, a.accepted, 0.04);  // MC error of peaked lobes.
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a.sampled[k], a.uniform[k], 0.03f * a.uniform[k] + 2e-3f);
        EXPECT_LE(a.sampled[k], max_albedo);
    }
}

}  // namespace glint
