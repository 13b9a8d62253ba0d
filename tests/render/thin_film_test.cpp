#include "render/thin_film.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <glm/common.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "image/luminance.h"
#include "render/fresnel.h"

namespace glint {
namespace {

/// Cosines from grazing to normal, with 0 itself and a near-grazing one.
std::vector<float> cosines() {
    std::vector<float> c = {0.0f, 1e-3f};
    for (int i = 1; i <= 20; ++i) c.push_back(float(i) / 20.0f);
    return c;
}

/// Base F0s of dielectrics (with and without a specular colour) and of metals, with channels
/// on both sides of the film indices tested, so that their phase shifts differ.
const glm::vec3 base_f0s[] = {glm::vec3(0.0f),
                              glm::vec3(0.04f),
                              glm::vec3(0.01f, 0.04f, 0.1f),
                              glm::vec3(0.25f),
                              glm::vec3(0.95f, 0.64f, 0.54f),  // Copper.
                              glm::vec3(0.9999f, 1.0f, 0.5f),
                              glm::vec3(1.0f)};

float max_difference(const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max({d.x, d.y, d.z});
}

TEST(ThinFilm, ZeroThicknessIsTheBaseFresnel) {
    // The film's index is eased to 1 at thickness 0, where the model reduces to Schlick's base
    // in float up to a few roundings (sqrt(f0)^2 against f0): 1e-6 is ten of them.
    for (float film_ior : {1.0f, 1.3f, 1.5f, 2.5f, 0.8f})
        for (const glm::vec3& f0 : base_f0s)
            for (float c : cosines())
                EXPECT_LE(max_difference(thin_film_fresnel(c, film_ior, 0.0f, f0),
                                         schlick_fresnel(f0, c)),
                          1e-6f)
                    << "film ior " << film_ior << " cos " << c << " f0 " << f0.x << "," << f0.y
                    << "," << f0.z;
}

TEST(ThinFilm, FilmOfIndexOneIsNoFilmAtAnyThickness) {
    for (float thickness : {10.0f, 250.0f, 400.0f, 1200.0f})
        for (const glm::vec3& f0 : base_f0s)
            for (float c : cosines())
                EXPECT_LE(max_difference(thin_film_fresnel(c, 1.0f, thickness, f0),
                                         schlick_fresnel(f0, c)),
                          1e-6f)
                    << "thickness " << thickness << " cos " << c;
}

/// The largest difference from the base at cos(theta) = c over F0s and thicknesses, for a film
/// of index `film_ior`.
float largest_departure_from_base(float c, float film_ior) {
    float largest = 0.0f;
    for (float thickness : {100.0f, 300.0f, 700.0f})
        for (const glm::vec3& f0 : base_f0s)
            largest =
                std::max(largest, max_difference(thin_film_fresnel(c, film_ior, thickness, f0),
                                                 schlick_fresnel(f0, c)));
    return largest;
}

TEST(ThinFilm, FilmFadesOutAsItsIndexNearsOne) {
    // The air-film interface's amplitude is about (eta - 1) / (2 c^2) once eta - 1 is well
    // below c^2 (at grazing angles every interface reflects, however close eta is to 1), and
    // the film's effect is at most twice that: linear in eta - 1, no jump at 1.
    for (float c : {0.05f, 0.2f, 0.5f, 1.0f}) {
        EXPECT_GT(largest_departure_from_base(c, 1.1f), 0.05f) << c;  // A film that is there.
        for (float excess : {1e-3f, 1e-4f, 1e-5f})
            if (excess < 0.25f * c * c) {
                EXPECT_LE(largest_departure_from_base(c, 1.0f + excess), excess / (c * c))
                    << "cos " << c << " ior 1 + " << excess;
            }
    }
}

TEST(ThinFilm, FilmFadesInContinuouslyFromZeroThickness) {
    const glm::vec3 glass(0.04f);
    float previous = 0.0f;
    for (float thickness : {1e-5f, 1e-4f, 1e-3f, 1e-2f}) {
        const float departure =
            max_difference(thin_film_fresnel(1.0f, 1.5f, thickness, glass), glass);
        EXPECT_GE(departure, previous) << thickness;
        previous = departure;
    }
    EXPECT_LT(max_difference(thin_film_fresnel(1.0f, 1.5f, 1e-5f, glass), glass), 1e-5f);
}

TEST(ThinFilm, ReflectanceIsWithinZeroAndOne) {
    for (int t = 0; t <= 120; ++t)
        for (int i = 0; i <= 15; ++i)
            for (const glm::vec3& f0 : base_f0s)
                for (float c : cosines()) {
                    const float thickness = 10.0f * float(t), film_ior = 1.0f + 0.1f * float(i);
                    const glm::vec3 f = thin_film_fresnel(c, film_ior, thickness, f0);
                    for (int k = 0; k < 3; ++k)
                        ASSERT_TRUE(f[k] >= 0.0f && f[k] <= 1.0f)  // False for NaN as well.
                            << f[k] << " at thickness " << thickness << " ior " << film_ior
                            << " cos " << c << " channel " << k;
                }
}

TEST(ThinFilm, TotalInternalReflectionInsideAFilmBelowTheOutsideIndex) {
    // A film of index 0.8 in air: the critical angle has cos = sqrt(1 - 0.8^2) = 0.6.
    const glm::vec3 glass(0.04f);
    for (float c : {0.0f, 0.3f, 0.59f})
        EXPECT_EQ(thin_film_fresnel(c, 0.8f, 300.0f, glass), glm::vec3(1.0f)) << c;
    // Continuous at the critical angle (the exact first interface reflects all there), though
    // steeply, as the refracted cosine grows with the square root of the distance; well below 1
    // away from it.
    float previous = 0.0f;
    for (float c : {0.61f, 0.601f, 0.6001f, 0.60001f, 0.600001f}) {
        const float f = thin_film_fresnel(c, 0.8f, 300.0f, glass).g;
        EXPECT_GT(f, previous) << c;
        previous = f;
    }
    EXPECT_GT(previous, 0.97f);  // 0.982 in double precision.
    EXPECT_LT(thin_film_fresnel(1.0f, 0.8f, 300.0f, glass).g, 0.2f);
}

TEST(ThinFilm, EachChannelDependsOnItsOwnF0Only) {
    // F0s on either side of the film's F0 (phase shift pi or 0) side by side.
    const glm::vec3 mixed(0.005f, 0.04f, 0.9f);
    for (float c : {0.2f, 0.7f, 1.0f})
        for (float thickness : {150.0f, 420.0f}) {
            const glm::vec3 f = thin_film_fresnel(c, 1.4f, thickness, mixed);
            for (int k = 0; k < 3; ++k)
                EXPECT_EQ(f[k], thin_film_fresnel(c, 1.4f, thickness, glm::vec3(mixed[k]))[k]);
        }
}

// --- An independent reference: Airy's formula per wavelength, integrated against the CIE 1931
// colour-matching functions as Wyman, Sloan and Shirley (2013) fit them in wavelength (the model
// fits their Fourier transform instead).

double piecewise_gaussian(double lambda, double mu, double sigma_below, double sigma_above) {
    const double t = (lambda - mu) / (lambda < mu ? sigma_below : sigma_above);
    return std::exp(-0.5 * t * t);
}

glm::dvec3 cie_1931(double l) {
    return {1.056 * piecewise_gaussian(l, 599.8, 37.9, 31.0) +
                0.362 * piecewise_gaussian(l, 442.0, 16.0, 26.7) -
                0.065 * piecewise_gaussian(l, 501.1, 20.4, 26.2),
            0.821 * piecewise_gaussian(l, 568.8, 46.9, 40.5) +
                0.286 * piecewise_gaussian(l, 530.9, 16.3, 31.1),
            1.217 * piecewise_gaussian(l, 437.0, 11.8, 36.0) +
                0.681 * piecewise_gaussian(l, 459.0, 26.0, 13.8)};
}

/// |r|^2 at normal incidence of a film (index eta, thickness d nm) on a base of index n, in air:
/// r = (r12 + r23 e^(i phi)) / (1 + r12 r23 e^(i phi)), phi = 4 pi eta d / lambda.
double airy_reflectance(double eta, double n, double d, double lambda) {
    const double r12 = (1.0 - eta) / (1.0 + eta), r23 = (eta - n) / (eta + n);
    const std::complex<double> e = std::polar(1.0, 4.0 * M_PI * eta * d / lambda);
    return std::norm((r12 + r23 * e) / (1.0 + r12 * r23 * e));
}

struct Reference {
    double luminance;  // The y-bar weighted mean reflectance.
    glm::dvec3 rgb;    // White-balanced: a flat spectrum R gives (R, R, R).
};

Reference airy_reference(double eta, double n, double d) {
    glm::dvec3 xyz(0.0), white(0.0);
    for (int l = 360; l <= 830; ++l) {
        const glm::dvec3 w = cie_1931(l);
        xyz += airy_reflectance(eta, n, d, l) * w;
        white += w;
    }
    const auto to_rec709 = [](const glm::dvec3& v) {
        return glm::dvec3(3.2404542 * v.x - 1.5371385 * v.y - 0.4985314 * v.z,
                          -0.9692660 * v.x + 1.8760108 * v.y + 0.0415560 * v.z,
                          0.0556434 * v.x - 0.2040259 * v.y + 1.0572252 * v.z);
    };
    return {xyz.y / white.y, to_rec709(xyz) / to_rec709(white)};
}

constexpr double water_like = 1.33, glass = 1.5;  // Glass's F0 is ((1.5 - 1) / 2.5)^2 = 0.04.

TEST(ThinFilm, MatchesAiryOnGlassAtNormalIncidence) {
    // Luminance: both integrate the same Airy series against y-bar, through two fits of it;
    // the third Fourier term, which the model drops, is ~1e-6 here (sqrt(R12 R23) = 0.0085), so
    // what differs is the fits: 2.1e-3 at most (575 nm) over 300-600 nm, where the oscillating
    // term's amplitude is 0.017 (a wrong phase shift would be off by up to twice that).
    // Colour: the spec converts the oscillating part without white balance, which makes red
    // swing 1.2 times as wide as in the balanced reference: up to 6.4e-3 here.
    for (int d = 300; d <= 600; d += 25) {
        const glm::vec3 f = thin_film_fresnel(1.0f, float(water_like), float(d), glm::vec3(0.04f));
        const Reference ref = airy_reference(water_like, glass, d);
        EXPECT_NEAR(luminance(f), ref.luminance, 3e-3) << d << " nm";
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(f[k], ref.rgb[k], 8e-3) << d << " nm, channel " << k;
    }
}

TEST(ThinFilm, MatchesAiryOnAStronglyReflectingBaseAtNormalIncidence) {
    // A film of index 2 on a base of F0 0.9 (index 38): sqrt(R12 R23) = 0.30, so the series'
    // second term is worth up to 0.011 here, and the two fits of y-bar agree within 0.002 at
    // these short path differences (up to 1000 nm): dropping the second term would fail.
    const double n = (1.0 + std::sqrt(0.9)) / (1.0 - std::sqrt(0.9));
    for (double d : {150.0, 200.0, 250.0}) {
        const glm::vec3 f = thin_film_fresnel(1.0f, 2.0f, float(d), glm::vec3(0.9f));
        EXPECT_NEAR(luminance(f), airy_reference(2.0, n, d).luminance, 3e-3) << d << " nm";
    }
}

TEST(ThinFilm, HueChangesWithThickness) {
    // Water on glass at normal incidence: 250 nm reflects mostly red, 400 nm mostly green, in
    // the model as in the Airy reference.
    const auto dominant = [](const auto& rgb) {
        return rgb.r >= rgb.g && rgb.r >= rgb.b ? 0 : rgb.g >= rgb.b ? 1 : 2;
    };
    const auto chromaticity = [](const glm::vec3& rgb) { return rgb / (rgb.r + rgb.g + rgb.b); };
    const glm::vec3 at250 = thin_film_fresnel(1.0f, float(water_like), 250.0f, glm::vec3(0.04f));
    const glm::vec3 at400 = thin_film_fresnel(1.0f, float(water_like), 400.0f, glm::vec3(0.04f));
    EXPECT_EQ(dominant(at250), 0);
    EXPECT_EQ(dominant(airy_reference(water_like, glass, 250.0).rgb), 0);
    EXPECT_EQ(dominant(at400), 1);
    EXPECT_EQ(dominant(airy_reference(water_like, glass, 400.0).rgb), 1);
    EXPECT_GT(max_difference(chromaticity(at250), chromaticity(at400)), 0.2f);
}

TEST(Iridescence, FactorZeroIsTheBaseBitForBit) {
    for (const glm::vec3& f0 : base_f0s)
        for (float c : cosines()) {
            const glm::vec3 base = schlick_fresnel(f0, c);
            const glm::vec3 film = thin_film_fresnel(c, 1.3f, 400.0f, f0);
            EXPECT_EQ(iridescence_fresnel_mix(base, film, 0.0f), base);
            EXPECT_EQ(iridescence_fresnel_mix(base, film, 1.0f), film);
            EXPECT_LE(max_difference(iridescence_fresnel_mix(base, film, 0.25f),
                                     0.75f * base + 0.25f * film),
                      1e-7f);
        }
    const glm::vec3 base(0.3f);
    EXPECT_EQ(iridescence_fresnel_mix(base, glm::vec3(NAN), 0.0f), base);
}

TEST(Iridescence, ThicknessFromTheTexturesGreenChannel) {
    const float lo = iridescence_default_thickness_min, hi = iridescence_default_thickness_max;
    EXPECT_EQ(lo, 100.0f);
    EXPECT_EQ(hi, 400.0f);
    EXPECT_EQ(iridescence_default_ior, 1.3f);
    EXPECT_EQ(iridescence_thickness(lo, hi, 0.0f), 100.0f);
    EXPECT_EQ(iridescence_thickness(lo, hi, 1.0f), 400.0f);  // No texture: the maximum.
    EXPECT_FLOAT_EQ(iridescence_thickness(lo, hi, 0.5f), 250.0f);
    EXPECT_FLOAT_EQ(iridescence_thickness(lo, hi, 0.25f), 175.0f);
    EXPECT_FLOAT_EQ(iridescence_thickness(800.0f, 200.0f, 0.25f), 650.0f);  // Min above max.
}

}  // namespace
}  // namespace glint
