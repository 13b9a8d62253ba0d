#include "render/material_eval.h"

#include "scene/texture.h"

namespace glint {
namespace {

/// The texture's value, or `fallback` when the slot has no (usable) texture.
glm::vec4 lookup(const Scene& scene, const TextureRef& ref, const SurfacePoint& s,
                 glm::vec4 fallback) {
    if (ref.texture < 0) return fallback;
    const Texture& tex = scene.textures[ref.texture];
    const glm::vec2 uv = ref.transform(s.texcoords[ref.texcoord == 1 ? 1 : 0]);
    return sample_texture(scene.images[tex.image], tex.sampler, uv);
}

}  // namespace

glm::vec4 base_color(const Scene& scene, const SurfacePoint& s) {
    const Material& m = scene.materials[s.material];
    return m.base_color_factor * lookup(scene, m.base_color_texture, s, glm::vec4(1.0f)) * s.color;
}

glm::vec3 emission(const Scene& scene, const SurfacePoint& s) {
    const Material& m = scene.materials[s.material];
    if (!s.front_face && !m.double_sided) return glm::vec3(0.0f);
    if (m.emissive_factor == glm::vec3(0.0f)) return glm::vec3(0.0f);
    const glm::vec3 tex = glm::vec3(lookup(scene, m.emissive_texture, s, glm::vec4(1.0f)));
    return m.emissive_factor * tex * m.emissive_strength;
}

ShadingParams shading_params(const Scene& scene, const SurfacePoint& s, float /*footprint*/) {
    const Material& m = scene.materials[s.material];
    ShadingParams p;
    const glm::vec4 color = base_color(scene, s);
    p.base_color = glm::vec3(color);
    p.alpha = color.a;
    p.metallic = m.metallic_factor;
    p.roughness = m.roughness_factor;
    p.emission = emission(scene, s);
    p.normal = s.shading_normal;
    p.unlit = m.unlit;
    p.specular = m.specular_factor;
    return p;
}

bool alpha_masked(const Scene& scene, const SurfacePoint& s) {
    const Material& m = scene.materials[s.material];
    return m.alpha_mode == AlphaMode::mask && base_color(scene, s).a < m.alpha_cutoff;
}

}  // namespace glint
