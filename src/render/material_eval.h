#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/surface.h"
#include "scene/scene.h"

namespace glint {

/// A glTF material's parameters at one surface point, with every texture applied: what a BSDF
/// needs, and nothing about how light scatters.
struct ShadingParams {
    glm::vec3 base_color{1.0f};  ///< Linear; factor x texture x vertex colour.
    float alpha = 1.0f;
    float metallic = 1.0f;
    float roughness = 1.0f;  ///< Perceptual (glTF) roughness; the GGX alpha is its square.
    glm::vec3 emission{0.0f};
    float occlusion = 1.0f;  ///< Ambient occlusion (for the direct and ao integrators only).
    float ior = 1.5f;        ///< KHR_materials_ior.
    float specular = 1.0f;   ///< KHR_materials_specular: strength of the dielectric F0.
    glm::vec3 specular_color{1.0f};
    float transmission = 0.0f;  ///< KHR_materials_transmission.
    // KHR_materials_diffuse_transmission: the share of the diffuse lobe that a Lambertian BTDF
    // takes (0 = none), and that BTDF's colour (linear).
    float diffuse_transmission = 0.0f;
    glm::vec3 diffuse_transmission_color{1.0f};
    /// KHR_materials_dispersion: 20 / Abbe number (0 = none); only a volume disperses.
    float dispersion = 0.0f;
    /// Transmission through an infinitely thin wall (no refraction): true unless the material
    /// has KHR_materials_volume with thicknessFactor > 0 (Material has thickness and attenuation).
    bool thin_walled = true;
    /// For a volume: the index of refraction on the far side of the surface over the index on
    /// the viewer's side. shading_params() assumes air outside (ior entering through the front
    /// face, 1 / ior leaving through the back); the path integrator sets it from the media the
    /// path is in, so that glass holding water refracts by their ratio.
    float relative_ior = 1.5f;
    /// Unit world-space shading normal after normal mapping, on the same side as
    /// SurfacePoint::shading_normal (the integrator flips both for back faces).
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    bool unlit = false;  ///< KHR_materials_unlit.
    // KHR_materials_clearcoat: the coat's weight and roughness (0 = no coat), and its unit
    // world-space normal (its own normal map, else the unmapped shading normal), on the same
    // side as `normal`.
    float clearcoat = 0.0f;
    float clearcoat_roughness = 0.0f;
    glm::vec3 clearcoat_normal{0.0f, 0.0f, 1.0f};
    // KHR_materials_anisotropy: strength in [0, 1] (0 = isotropic) and the unit world-space
    // direction along which the GGX lobes widen, in the tangent plane.
    float anisotropy = 0.0f;
    glm::vec3 anisotropy_direction{1.0f, 0.0f, 0.0f};
    // KHR_materials_iridescence: the film's weight (0 = none), index and thickness in nm.
    float iridescence = 0.0f;
    float iridescence_ior = 1.3f;
    float iridescence_thickness = 400.0f;
    // KHR_materials_sheen (black = no sheen).
    glm::vec3 sheen_color{0.0f};
    float sheen_roughness = 0.0f;
};

/// Evaluates the hit's material. `footprint` is the world-space width of the ray's footprint at
/// the hit (0 = sharpest texture level), for filtered texture lookups.
ShadingParams shading_params(const Scene& scene, const SurfacePoint& s, float footprint = 0.0f);

/// Base colour and alpha: factor x texture x vertex colour (glTF 3.9.2), linear.
glm::vec4 base_color(const Scene& scene, const SurfacePoint& s, float footprint = 0.0f);

/// Emitted radiance towards the viewer: emissiveFactor x emissiveTexture x strength, from the
/// front face only unless the material is double-sided.
glm::vec3 emission(const Scene& scene, const SurfacePoint& s, float footprint = 0.0f);
/// The same for a material whose emissive texture reads `texel` at the point (1 without one).
glm::vec3 emission(const Material& m, bool front_face, const glm::vec3& texel);

/// Whether the hit is cut away by alphaMode MASK (alpha below the cutoff).
bool alpha_masked(const Scene& scene, const SurfacePoint& s);

}  // namespace glint
