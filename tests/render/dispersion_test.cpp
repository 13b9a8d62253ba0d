// KHR_materials_dispersion: the index of refraction per wavelength, the colour a wavelength
// carries, and a prism's deviation by Snell's law.
#include "render/dispersion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "render/dielectric.h"

namespace glint {
namespace {

constexpr float line_f = 486.1f, line_d = 587.6f, line_c = 656.3f;  // Fraunhofer lines, nm.

TEST(Dispersion, IndexFollowsTheAbbeNumber) {
    for (float ior : {1.5f, 1.7f, 2.4f})
        for (float dispersion : {0.2f, 0.5f, 1.0f}) {
            EXPECT_NEAR(dispersive_ior(ior, dispersion, line_d), ior, 1e-4f);
            // V_d = (n_d - 1) / (n_F - n_C) = 20 / dispersion.
            const float n_f = dispersive_ior(ior, dispersion, line_f);
            const float n_c = dispersive_ior(ior, dispersion, line_c);
            EXPECT_NEAR((ior - 1.0f) / (n_f - n_c), 20.0f / dispersion, 0.01f * 20.0f / dispersion);
            EXPECT_GT(dispersive_ior(ior, dispersion, 400.0f),
                      dispersive_ior(ior, dispersion, 700.0f));
        }
    EXPECT_EQ(dispersive_ior(1.5f, 0.0f, 400.0f), 1.5f);  // No dispersion: one index.
    EXPECT_GE(dispersive_ior(1.01f, 50.0f, 780.0f), 1.0f);
}

TEST(Dispersion, WavelengthsAverageToWhite) {
    glm::dvec3 mean(0.0);
    constexpr int n = 4000;
    for (int i = 0; i < n; ++i)
        mean += glm::dvec3(wavelength_weight(shortest_wavelength +
                                             (longest_wavelength - shortest_wavelength) *
                                                 (float(i) + 0.5f) / n)) /
                double(n);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], 1.0, 1e-3) << k;
    const glm::vec3 blue = wavelength_weight(450.0f), red = wavelength_weight(640.0f);
    const glm::vec3 green = wavelength_weight(530.0f);
    EXPECT_GT(blue.b, std::max(blue.r, blue.g));
    EXPECT_GT(red.r, std::max(red.g, red.b));
    EXPECT_GT(green.g, std::max(green.r, green.b));
}

TEST(Dispersion, PrismDeviatesEachWavelengthBySnellsLaw) {
    // A 60-degree prism in the xz plane: light enters the face with normal n1 at 50 degrees and
    // leaves through the face with normal n2. Its deviation is theta1 + theta2' - apex with
    // sin(theta1') = sin(theta1) / n, theta2 = apex - theta1', sin(theta2') = n sin(theta2).
    const double apex = M_PI / 3.0, theta1 = 50.0 * M_PI / 180.0;
    // The faces' outward normals, apex up: 180 degrees - apex apart.
    const glm::vec3 n1(float(-std::cos(apex / 2)), 0.0f, float(std::sin(apex / 2)));
    const glm::vec3 n2(float(std::cos(apex / 2)), 0.0f, float(std::sin(apex / 2)));
    // Incoming at theta1 from -n1, along face 1 towards the apex (so theta2 = apex - theta1').
    const glm::vec3 t1 = glm::normalize(glm::cross(glm::vec3(0, 1, 0), n1));
    const glm::vec3 d_in = float(-std::cos(theta1)) * n1 + float(std::sin(theta1)) * t1;
    double last = 0.0;
    for (float nm : {440.0f, 520.0f, 600.0f, 680.0f}) {
        const float n = dispersive_ior(1.6f, 1.0f, nm);
        const std::optional<glm::vec3> inside = refract(-d_in, n1, n);  // refract() takes w out.
        ASSERT_TRUE(inside);
        // Leaving: seen from inside, face 2's normal points back in (-n2).
        const std::optional<glm::vec3> out = refract(-*inside, -n2, 1.0f / n);
        ASSERT_TRUE(out) << nm;
        const double deviation = std::acos(std::clamp(double(glm::dot(d_in, *out)), -1.0, 1.0));
        const double t1p = std::asin(std::sin(theta1) / n), t2 = apex - t1p;
        const double expected = theta1 + std::asin(n * std::sin(t2)) - apex;
        EXPECT_NEAR(deviation, expected, 2e-5) << nm << " nm";
        if (last > 0.0) {
            EXPECT_LT(deviation, last) << "red bends less than blue";
        }
        last = deviation;
    }
}

}  // namespace
}  // namespace glint
