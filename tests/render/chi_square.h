#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace glint {

/// Pearson's chi-square test of sample counts against the counts a pdf predicts, bin by bin.
struct ChiSquare {
    double statistic = 0.0;
    int dof = -1;  ///< Degrees of freedom: the bins compared, less one.
    /// Bins expecting fewer than 5 samples are pooled, as the test requires; when even their
    /// sum expects fewer than 5 they are left out, and the caller checks the pooled count.
    double pooled_expected = 0.0, pooled_observed = 0.0;

    /// Wilson-Hilferty: the cube root of statistic / dof is about normal; z > 5 is p < 3e-7.
    double z() const {
        const double k = dof;
        return (std::cbrt(statistic / k) - (1.0 - 2.0 / (9.0 * k))) / std::sqrt(2.0 / (9.0 * k));
    }
};

inline ChiSquare chi_square(const std::vector<double>& expected,
                            const std::vector<double>& observed) {
    ChiSquare c;
    const auto add = [&](double e, double o) {
        c.statistic += (o - e) * (o - e) / e;
        ++c.dof;
    };
    for (std::size_t b = 0; b < expected.size(); ++b) {
        if (expected[b] < 5.0) {
            c.pooled_expected += expected[b];
            c.pooled_observed += observed[b];
        } else {
            add(expected[b], observed[b]);
        }
    }
    if (c.pooled_expected >= 5.0) add(c.pooled_expected, c.pooled_observed);
    return c;
}

}  // namespace glint
