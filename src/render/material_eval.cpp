#include "render/material_eval.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "render/anisotropy.h"
#include "render/specular_glossiness.h"
#include "render/thin_film.h"
#include "scene/texture.h"

namespace glint {
namespace {

/// How far above the geometric surface a bent-back mapped normal ends up (cosine).
constexpr float min_normal_elevation = 0.01f;

/// The value of the slot's texture at the hit. `footprint` is the ray footprint's world-space
/// width at the hit (0 = level 0).
[[gnu::noinline]] glm::vec4 texel(const Scene& scene, const TextureRef& ref, const SurfacePoint& s,
                                  float footprint) {
    const Texture& tex = scene.textures[ref.texture];
    const int set = ref.texcoord == 1 ? 1 : 0;
    const glm::vec2 uv = ref.transform(s.texcoords[set]);
    const RgbaImage& level0 = scene.images[tex.image];
    if (!(footprint > 0.0f) || tex.image >= scene.mip_levels.size())
        return sample_texture(level0, tex.sampler, uv);
    const float lod = texture_lod(footprint, s.uv_density[set], ref.uv_scale(), level0);
    return sample_texture(level0, scene.mip_levels[tex.image], tex.sampler, uv, lod);
}

/// The texture's value, or `fallback` when the slot has no texture: inline, since most slots of
/// most materials are empty.
glm::vec4 lookup(const Scene& scene, const TextureRef& ref, const SurfacePoint& s,
                 glm::vec4 fallback, float footprint) {
    return ref.texture < 0 ? fallback : texel(scene, ref, s, footprint);
}

/// The normal-mapped shading normal (glTF 3.9.3): normalize(TBN * ((2 tex - 1) * (scale,
/// scale, 1))), with T the surface tangent, B = cross(N, T) * w and N the shading normal.
/// `map` is the normal texture (the base's, or the clear coat's) and `scale` its scale.
glm::vec3 mapped_normal(const Scene& scene, const TextureRef& map, float scale,
                        const SurfacePoint& s, float footprint) {
    const glm::vec3& n = s.shading_normal;
    if (map.texture < 0) return n;
    const glm::vec3 tex = glm::vec3(lookup(scene, map, s, glm::vec4(0.5f, 0.5f, 1, 1), footprint));
    const glm::vec3 c = (2.0f * tex - 1.0f) * glm::vec3(scale, scale, 1.0f);
    const glm::vec3 t = glm::vec3(s.tangent);
    const glm::vec3 b = glm::cross(n, t) * s.tangent.w;
    glm::vec3 mapped = c.x * t + c.y * b + c.z * n;
    float len = glm::length(mapped);
    if (!(len > 1e-12f) || !std::isfinite(len)) return n;
    mapped /= len;
    // A mapped normal below the geometric surface (steep texels on a curved or tilted
    // interpolated normal, or a large scale) would make the BSDF shade the inside: clamp it to
    // just above the geometric tangent plane, keeping its azimuth. Flipping it would turn a
    // slightly-too-steep texel into a mirror-image slope, a visible discontinuity.
    const glm::vec3& ng = s.geometric_normal;
    const float elevation = glm::dot(mapped, ng);
    if (elevation < min_normal_elevation) {
        mapped += (min_normal_elevation - elevation) * ng;
        len = glm::length(mapped);
        mapped = len > 1e-12f ? mapped / len : n;
    }
    return mapped;
}

}  // namespace

glm::vec4 base_color(const Scene& scene, const SurfacePoint& s, float footprint) {
    const Material& m = scene.materials[s.material];
    return m.base_color_factor *
           lookup(scene, m.base_color_texture, s, glm::vec4(1.0f), footprint) * s.color;
}

glm::vec3 emission(const Material& m, bool front_face, const glm::vec3& texel) {
    if (!front_face && !m.double_sided) return glm::vec3(0.0f);
    if (m.emissive_factor == glm::vec3(0.0f)) return glm::vec3(0.0f);
    return m.emissive_factor * texel * m.emissive_strength;
}

glm::vec3 emission(const Scene& scene, const SurfacePoint& s, float footprint) {
    const Material& m = scene.materials[s.material];
    if (!s.front_face && !m.double_sided) return glm::vec3(0.0f);
    if (m.emissive_factor == glm::vec3(0.0f)) return glm::vec3(0.0f);
    return emission(m, s.front_face,
                    glm::vec3(lookup(scene, m.emissive_texture, s, glm::vec4(1.0f), footprint)));
}

ShadingParams shading_params(const Scene& scene, const SurfacePoint& s, float footprint) {
    const Material& m = scene.materials[s.material];
    const glm::vec4 one(1.0f);
    ShadingParams p;
    const glm::vec4 color = base_color(scene, s, footprint);
    p.base_color = glm::vec3(color);
    p.alpha = color.a;
    // glTF 3.9.2: roughness in G, metalness in B, both linear.
    const glm::vec4 mr = lookup(scene, m.metallic_roughness_texture, s, one, footprint);
    p.metallic = m.metallic_factor * mr.b;
    p.roughness = m.roughness_factor * mr.g;
    p.emission = emission(scene, s, footprint);
    const float ao = lookup(scene, m.occlusion_texture, s, one, footprint).r;
    p.occlusion = 1.0f + m.occlusion_strength * (ao - 1.0f);
    p.ior = m.ior;
    p.specular = m.specular_factor * lookup(scene, m.specular_texture, s, one, footprint).a;
    p.specular_color = m.specular_color_factor *
                       glm::vec3(lookup(scene, m.specular_color_texture, s, one, footprint));
    p.transmission =
        m.transmission_factor * lookup(scene, m.transmission_texture, s, one, footprint).r;
    p.thin_walled = m.thin_walled();
    p.relative_ior = s.front_face ? m.ior : 1.0f / m.ior;
    if (m.diffuse_transmission_factor > 0.0f) {
        // Strength in A of its (linear) texture, colour in RGB of its sRGB one.
        p.diffuse_transmission = m.diffuse_transmission_factor *
                                 lookup(scene, m.diffuse_transmission_texture, s, one, footprint).a;
        p.diffuse_transmission_color =
            m.diffuse_transmission_color_factor *
            glm::vec3(lookup(scene, m.diffuse_transmission_color_texture, s, one, footprint));
    }
    p.dispersion = m.dispersion;
    if (m.specular_glossiness) {
        // RGB = specular (decoded from sRGB), A = glossiness (linear), times the factors.
        const SpecularGlossiness& sg = *m.specular_glossiness;
        const glm::vec4 t = lookup(scene, sg.specular_glossiness_texture, s, one, footprint);
        p = from_specular_glossiness(p, sg.specular_factor * glm::vec3(t),
                                     sg.glossiness_factor * t.a);
    }
    p.normal = mapped_normal(scene, m.normal_texture, m.normal_scale, s, footprint);
    p.unlit = m.unlit;
    if (m.clearcoat_factor > 0.0f) {
        // The coat's textures: weight in R, roughness in G (KHR_materials_clearcoat).
        p.clearcoat = m.clearcoat_factor * lookup(scene, m.clearcoat_texture, s, one, footprint).r;
        p.clearcoat_roughness = m.clearcoat_roughness_factor *
                                lookup(scene, m.clearcoat_roughness_texture, s, one, footprint).g;
        // Without its own map the coat is smooth: the base's normal map does not apply to it.
        p.clearcoat_normal = mapped_normal(scene, m.clearcoat_normal_texture,
                                           m.clearcoat_normal_scale, s, footprint);
    }
    if (m.anisotropy_strength > 0.0f) {
        const glm::vec3 texel =
            m.anisotropy_texture.texture < 0
                ? default_anisotropy_texel
                : glm::vec3(lookup(scene, m.anisotropy_texture, s, one, footprint));
        const Anisotropy a = anisotropy(m.anisotropy_strength, m.anisotropy_rotation, texel);
        const glm::vec3 t = glm::vec3(s.tangent);
        const glm::vec3 b = glm::cross(s.shading_normal, t) * s.tangent.w;
        p.anisotropy = a.strength;
        p.anisotropy_direction = anisotropy_direction(a.direction, t, b, p.normal);
    }
    if (m.iridescence_factor > 0.0f) {
        // Weight in R of its texture, thickness between the bounds by G of its own.
        p.iridescence =
            m.iridescence_factor * lookup(scene, m.iridescence_texture, s, one, footprint).r;
        p.iridescence_ior = m.iridescence_ior;
        p.iridescence_thickness = iridescence_thickness(
            m.iridescence_thickness_min, m.iridescence_thickness_max,
            lookup(scene, m.iridescence_thickness_texture, s, one, footprint).g);
    }
    if (m.sheen_color_factor != glm::vec3(0.0f)) {
        // Colour in RGB, roughness in A (KHR_materials_sheen).
        p.sheen_color = m.sheen_color_factor *
                        glm::vec3(lookup(scene, m.sheen_color_texture, s, one, footprint));
        p.sheen_roughness = m.sheen_roughness_factor *
                            lookup(scene, m.sheen_roughness_texture, s, one, footprint).a;
    }
    return p;
}

bool alpha_masked(const Scene& scene, const SurfacePoint& s) {
    const Material& m = scene.materials[s.material];
    return m.alpha_mode == AlphaMode::mask && base_color(scene, s).a < m.alpha_cutoff;
}

}  // namespace glint
