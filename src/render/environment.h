#pragma once

#include <algorithm>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>

#include "image/rgba_image.h"
#include "scene/scene.h"

namespace glint {

/// A direction towards the environment drawn by Environment::sample.
struct EnvSample {
    glm::vec3 wi{0.0f};        ///< Unit direction from the shading point towards the sky.
    glm::vec3 radiance{0.0f};  ///< eval(wi).
    float pdf = 0.0f;          ///< Solid-angle density of wi; 0 means no sample (black sky).
};

/// How an environment map is placed: a radiance multiplier and a turn about +Y.
struct EnvironmentPlacement {
    float intensity = 1.0f;
    /// Degrees, right-handed about +Y (seen from above, counter-clockwise): with 90, what the
    /// unrotated map shows at +X appears at -Z.
    float rotate_degrees = 0.0f;
};

class EnvironmentMap;

/// Radiance arriving from infinitely far away, seen where rays escape the scene: black, a
/// constant, or an equirectangular map (also how the analytic sky is drawn, see sky.h). Maps are
/// importance-sampled in proportion to luminance x sin(theta) over their texels, looked up
/// nearest-texel, so that pdf() is exactly the density sample() draws from.
/// Immutable after construction; copies share the map, and every method may be called from any
/// number of threads.
class Environment {
  public:
    /// Black: no light from outside.
    Environment() = default;
    /// A uniform radiance from every direction (components finite and >= 0).
    explicit Environment(const glm::vec3& radiance);
    /// An equirectangular map (see equirect.h for which pixel faces where), alpha ignored;
    /// negative and non-finite texels count as black. Any size, not only 2:1.
    static Environment equirect(const RgbaImage& image, const EnvironmentPlacement& placement = {});

    /// The radiance arriving along -dir, i.e. seen looking towards dir (any length but zero).
    glm::vec3 eval(const glm::vec3& dir) const;
    /// A direction drawn from two uniform numbers in [0, 1): uniform over the sphere for a
    /// constant, in proportion to luminance x texel solid angle for a map.
    EnvSample sample(glm::vec2 u) const;
    /// The solid-angle density with which sample() draws dir (any length but zero).
    float pdf(const glm::vec3& dir) const;
    /// True when no direction has any radiance: sampling it is pointless.
    bool is_black() const { return !map_ && radiance_ == glm::vec3(0.0f); }
    /// True for a constant that is not black: the same radiance from every direction, which
    /// sample() can only draw uniformly, knowing nothing a BSDF does not.
    bool is_uniform() const { return !map_ && !is_black(); }
    /// The radiance integrated over the whole sphere (W/m^2 per channel for radiance in W/m^2/sr);
    /// exact for the nearest-texel lookup. Total power reaching a scene of bounding radius r is
    /// pi r^2 times this (pbrt's Phi for infinite lights), a weight for choosing among lights.
    glm::vec3 integral() const;

  private:
    glm::vec3 radiance_{0.0f};                   ///< The constant; unused with a map.
    std::shared_ptr<const EnvironmentMap> map_;  ///< Null unless a map.
};

/// A clay render's lighting: black when something in the scene is meant to light it, else a
/// uniform white sky. glint render's default until the studio (render/studio.h); glint bench's
/// path workload keeps it, so that its figures stay comparable with earlier measurements.
/// Punctual lights count, and so do emissive materials brighter than 1 (that takes
/// KHR_materials_emissive_strength): at strength 1 or below, emission is the glow of a screen
/// or an LED texture, far too weak to be a model's only light.
inline Environment clay_environment(const Scene& scene) {
    bool lit = !scene.lights.empty();
    for (const Material& m : scene.materials) {
        const glm::vec3 e = m.emissive_factor * m.emissive_strength;
        lit = lit || std::max(e.x, std::max(e.y, e.z)) > 1.0f;
    }
    return lit ? Environment() : Environment(glm::vec3(1.0f));
}

}  // namespace glint
