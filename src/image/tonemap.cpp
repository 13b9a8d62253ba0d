#include "image/tonemap.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/mat3x3.hpp>
#include <limits>

namespace glint {
namespace {

// Khronos PBR Neutral tone mapper (Khronos 3D Commerce, 2024), from its published definition:
// a small toe offset, identity up to the compression start, then a hyperbolic shoulder with a
// desaturation towards white so that bright saturated colours keep their hue.
glm::vec3 pbr_neutral(glm::vec3 c) {
    constexpr float start_compression = 0.8f - 0.04f;
    constexpr float desaturation = 0.15f;
    const float x = std::min(c.r, std::min(c.g, c.b));
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    c -= offset;
    const float peak = std::max(c.r, std::max(c.g, c.b));
    if (peak < start_compression) return c;
    constexpr float d = 1.0f - start_compression;
    const float new_peak = 1.0f - d * d / (peak + d - start_compression);
    c *= new_peak / peak;
    const float g = 1.0f - 1.0f / (desaturation * (peak - new_peak) + 1.0f);
    return glm::mix(c, glm::vec3(new_peak), g);
}

/// A 3x3 matrix written row by row as the papers print it (glm is column-major).
glm::mat3 rows(glm::vec3 r0, glm::vec3 r1, glm::vec3 r2) {
    return glm::transpose(glm::mat3(r0, r1, r2));
}

// Stephen Hill's fit of the ACES reference rendering transform plus the sRGB 100-nit output
// transform (the "ACESFitted" of MJP's BakingLab): linear sRGB into a space close to ACES AP1
// with the RRT's saturation folded in, a rational curve fitted to RRT + ODT, and back. Mid grey
// 0.18 comes out at 0.106; the curve's limit is 1.0165, clipped to 1.
glm::vec3 aces_fitted(const glm::vec3& c) {
    static const glm::mat3 input =
        rows({0.59719f, 0.35458f, 0.04823f}, {0.07600f, 0.90834f, 0.01566f},
             {0.02840f, 0.13383f, 0.83777f});
    static const glm::mat3 output =
        rows({1.60475f, -0.53108f, -0.07367f}, {-0.10208f, 1.10813f, -0.00605f},
             {-0.00327f, -0.07276f, 1.07602f});
    // Bounded so that v * v cannot overflow; the curve is flat to 1e-6 long before.
    const glm::vec3 v = glm::min(input * c, glm::vec3(1e6f));
    const glm::vec3 a = v * (v + 0.0245786f) - 0.000090537f;
    const glm::vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return output * (a / b);
}

// AgX (Troy Sobotka's, the base of Blender 4's view transform) in the minimal form of Benjamin
// Wrensch (2023): the inset matrix, log2 encoding over [-12.47, +4.03] EV around mid grey, his
// 6th-order polynomial fit of the default contrast sigmoid, the outset matrix, and the 2.2 power
// that takes the sigmoid's display encoding back to linear for the sRGB encoding after it.
glm::vec3 agx(const glm::vec3& c) {
    static const glm::mat3 inset =
        rows({0.842479062253094f, 0.0784335999999992f, 0.0792237451477643f},
             {0.0423282422610123f, 0.878468636469772f, 0.0791661274605434f},
             {0.0423756549057051f, 0.0784336f, 0.879142973793104f});
    static const glm::mat3 outset =
        rows({1.19687900512017f, -0.0980208811401368f, -0.0990297440797205f},
             {-0.0528968517574562f, 1.15190312990417f, -0.0989611768448433f},
             {-0.0529716355144438f, -0.0980434501171241f, 1.15107367264116f});
    constexpr float min_ev = -12.47393f, max_ev = 4.026069f;
    glm::vec3 x = glm::clamp(glm::log2(glm::max(inset * c, glm::vec3(1e-10f))), min_ev, max_ev);
    x = (x - min_ev) / (max_ev - min_ev);
    const glm::vec3 x2 = x * x, x4 = x2 * x2;
    const glm::vec3 sigmoid = 15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x +
                              0.4298f * x2 + 0.1191f * x - 0.00232f;
    return glm::pow(glm::max(outset * sigmoid, glm::vec3(0.0f)), glm::vec3(2.2f));
}

}  // namespace

bool parse_tonemap(std::string_view name, Tonemap& out) {
    if (name == "none")
        out = Tonemap::none;
    else if (name == "neutral")
        out = Tonemap::neutral;
    else if (name == "aces")
        out = Tonemap::aces;
    else if (name == "agx")
        out = Tonemap::agx;
    else
        return false;
    return true;
}

glm::vec3 tonemap(const glm::vec3& linear, float exposure_ev, Tonemap curve) {
    // Infinite input (an overexposed film) would turn into inf / inf = NaN inside the curves.
    constexpr float largest = std::numeric_limits<float>::max();
    glm::vec3 c = glm::clamp(linear * std::exp2(exposure_ev), glm::vec3(0.0f), glm::vec3(largest));
    switch (curve) {
        case Tonemap::neutral:
            c = pbr_neutral(c);
            break;
        case Tonemap::aces:
            c = aces_fitted(c);
            break;
        case Tonemap::agx:
            c = agx(c);
            break;
        case Tonemap::none:
            break;
    }
    return glm::clamp(c, glm::vec3(0.0f), glm::vec3(1.0f));
}

}  // namespace glint
