#include "render/thin_film.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "render/fresnel.h"
#include "render/sampling.h"

namespace glint {
namespace {

/// Over the first 0.03 nm the film's index is eased from the outside's (1) to its own, as the
/// Khronos sample viewer does: the two-term model at zero path difference is not quite the bare
/// base, so without the ramp the film would switch on at full strength at the first nanometre.
constexpr float fade_in_thickness_nm = 0.03f;

/// Upper bound of the spec's R12 R23, which keeps 1 / (1 - R12 R23) finite.
constexpr float max_interreflection = 0.9999f;

float smoothstep01(float x) {
    const float t = std::clamp(x, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

/// Unpolarised reflectance from air into a dielectric of index eta, at the cosines c1 of the
/// incident and c2 of the refracted angle. Exact rather than the spec's Schlick: Schlick with
/// F0 = 0 still reflects (1 - c)^5, so a film of index 1 would not vanish at grazing angles.
float air_to_dielectric_fresnel(float c1, float c2, float eta) {
    const float s_den = c1 + eta * c2, p_den = eta * c1 + c2;
    if (!(s_den > 0.0f)) return 0.0f;  // Grazing on a film of index 1: no interface at all.
    const float s = (c1 - eta * c2) / s_den, p = (eta * c1 - c2) / p_den;
    return 0.5f * (s * s + p * p);
}

/// The reflection amplitude at normal incidence from a film of index eta into a base of F0
/// `f0` against air, i.e. (n - eta) / (n + eta) with n = (1 + sqrt f0) / (1 - sqrt f0) (the
/// spec's inverse Schlick), written without n so that f0 = 1 (n infinite) needs no guard and
/// eta = 1 gives back sqrt f0. Negative when the base is the less dense: a phase shift of pi.
glm::vec3 film_to_base_amplitude(const glm::vec3& f0, float eta) {
    const glm::vec3 s = glm::sqrt(glm::clamp(f0, 0.0f, 1.0f));
    return ((1.0f - eta) + s * (1.0f + eta)) / ((1.0f + eta) + s * (1.0f - eta));
}

glm::vec3 xyz_to_rec709(const glm::vec3& xyz) {
    return {3.2404542f * xyz.x - 1.5371385f * xyz.y - 0.4985314f * xyz.z,
            -0.9692660f * xyz.x + 1.8760108f * xyz.y + 0.0415560f * xyz.z,
            0.0556434f * xyz.x - 0.2040259f * xyz.y + 1.0572252f * xyz.z};
}

/// One Gaussian of Belcour and Barla's fit of the colour-matching functions' Fourier
/// transform: amplitude sqrt(2 pi variance) (the Gaussian's integral), over the integral of
/// y-bar, 1.0685e-7, so that each of X, Y, Z is 1 at zero path difference.
struct SensitivityLobe {
    float amplitude, frequency, variance;  // Frequency and variance in 1/m and 1/m^2.
    int channel;                           // 0, 1, 2: X, Y, Z.
};

SensitivityLobe lobe(float value, float frequency, float variance, int channel) {
    return {value * std::sqrt(2.0f * pi * variance) / 1.0685e-7f, frequency, variance, channel};
}

const SensitivityLobe sensitivity_lobes[] = {
    lobe(5.4856e-13f, 1.6810e+06f, 4.3278e+09f, 0), lobe(9.7470e-14f, 2.2399e+06f, 4.5282e+09f, 0),
    lobe(4.4201e-13f, 1.7953e+06f, 9.3046e+09f, 1), lobe(5.2481e-13f, 2.2084e+06f, 6.6121e+09f, 2)};

/// The spectral integrals of cos(2 pi m opd / lambda) against the colour-matching functions,
/// as linear Rec.709, for m = 1 and 2. The second comes from the first's cos and exp by
/// cos 2x = 2 cos^2 x - 1 and exp(-4 v p^2) = exp(-v p^2)^4.
struct CosineSensitivities {
    glm::vec3 first, second;
};

CosineSensitivities cosine_sensitivities(float opd_nm) {
    const float phase = 2.0f * pi * opd_nm * 1e-9f;
    glm::vec3 first(0.0f), second(0.0f);
    for (const SensitivityLobe& l : sensitivity_lobes) {
        const float c = std::cos(l.frequency * phase);
        const float e = std::exp(-l.variance * phase * phase);
        const float e2 = e * e;
        first[l.channel] += l.amplitude * c * e;
        second[l.channel] += l.amplitude * (2.0f * c * c - 1.0f) * (e2 * e2);
    }
    return {xyz_to_rec709(first), xyz_to_rec709(second)};
}

}  // namespace

glm::vec3 thin_film_fresnel(float cos_theta, float film_ior, float thickness_nm,
                            const glm::vec3& base_f0) {
    const float c1 = std::clamp(cos_theta, 0.0f, 1.0f);
    const float thickness = std::max(thickness_nm, 0.0f);
    // Exactly 1 at thickness 0, which leaves the base alone (see below).
    const float eta = glm::mix(1.0f, film_ior, smoothstep01(thickness / fade_in_thickness_nm));

    // Snell's law into the film, written so that eta = 1 gives back c1 exactly.
    const float cos2_sq = (c1 * c1 + (eta - 1.0f) * (eta + 1.0f)) / (eta * eta);
    if (cos2_sq < 0.0f) return glm::vec3(1.0f);  // Total internal reflection (eta < 1).
    const float c2 = std::sqrt(cos2_sq);

    const float r12 = air_to_dielectric_fresnel(c1, c2, eta);
    const float t121 = 1.0f - r12;
    const glm::vec3 amplitude23 = film_to_base_amplitude(base_f0, eta);
    const glm::vec3 r23 = schlick_fresnel(amplitude23 * amplitude23, c2);

    // Airy's sum as a Fourier series in the phase (Belcour and Barla, eq. 10): a constant term
    // and cosines of the optical path difference, of which the spec keeps two. With no first
    // interface (r12 = 0) every cosine term is 0 and the constant is r23: the bare base. The
    // spec's lower bound of 1e-5 on r12 r23 would break that; it guarded nothing here.
    const glm::vec3 r123 = glm::min(r12 * r23, max_interreflection);
    const glm::vec3 sqrt_r123 = glm::sqrt(r123);
    const glm::vec3 rs = t121 * t121 * r23 / (1.0f - r123);
    const glm::vec3 c_first = (rs - t121) * sqrt_r123;
    const glm::vec3 c_second = c_first * sqrt_r123;

    // The phase shifts are 0 or pi: reflecting back off the air costs pi when the film is the
    // denser, off the base when the base is the less dense. As a sign s of the first term (the
    // second's is s^2 = 1), each channel gets the spectral integral of its own phase; the spec
    // feeds the R, G, B phases to the X, Y, Z lobes, which differs only when they disagree.
    const float sign21 = eta >= 1.0f ? -1.0f : 1.0f;
    const auto sign23 = [](float amplitude) { return amplitude < 0.0f ? -1.0f : 1.0f; };
    const glm::vec3 sign =
        sign21 * glm::vec3(sign23(amplitude23.x), sign23(amplitude23.y), sign23(amplitude23.z));
    const CosineSensitivities s = cosine_sensitivities(2.0f * eta * thickness * c2);
    const glm::vec3 f = r12 + rs + 2.0f * (sign * c_first * s.first + c_second * s.second);
    // Two terms of the series and the colour conversion can overshoot where the film rings
    // strongly (metals at grazing angles, by up to a quarter) or undershoot (red near 550 nm).
    return glm::clamp(f, 0.0f, 1.0f);
}

glm::vec3 iridescence_fresnel_mix(const glm::vec3& base, const glm::vec3& film, float iridescence) {
    if (iridescence <= 0.0f) return base;  // Bit for bit, whatever the film.
    return glm::mix(base, film, iridescence);
}

float iridescence_thickness(float thickness_min, float thickness_max, float texture_g) {
    return glm::mix(thickness_min, thickness_max, texture_g);
}

}  // namespace glint
