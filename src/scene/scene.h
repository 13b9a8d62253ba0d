#pragma once

#include <cmath>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geometry/aabb.h"
#include "geometry/instance.h"
#include "geometry/triangle.h"
#include "image/rgba_image.h"
#include "scene/texture.h"

namespace glint {

/// A material slot's texture: an index into Scene::textures (-1 = none), its UV set, and the
/// KHR_texture_transform affine map applied to the UVs (rows of a 2x3 matrix; identity when
/// the extension is absent).
struct TextureRef {
    int texture = -1;
    int texcoord = 0;
    glm::vec3 uv_row0{1.0f, 0.0f, 0.0f};
    glm::vec3 uv_row1{0.0f, 1.0f, 0.0f};

    glm::vec2 transform(glm::vec2 uv) const {
        const glm::vec3 h(uv, 1.0f);
        return {uv_row0.x * h.x + uv_row0.y * h.y + uv_row0.z,
                uv_row1.x * h.x + uv_row1.y * h.y + uv_row1.z};
    }

    /// How much the transform stretches UV lengths: sqrt |det| of its linear part.
    float uv_scale() const {
        return std::sqrt(std::abs(uv_row0.x * uv_row1.y - uv_row0.y * uv_row1.x));
    }
};

enum class AlphaMode { opaque, mask, blend };

/// KHR_materials_pbrSpecularGlossiness's specular and glossiness (its diffuse is the material's
/// base colour). Textures multiply factors per texel, so the conversion to metallic-roughness
/// happens per shading point (render/specular_glossiness.h).
struct SpecularGlossiness {
    glm::vec3 specular_factor{1.0f};  ///< Linear F0.
    float glossiness_factor = 1.0f;   ///< 1 = mirror; roughness = 1 - glossiness.
    /// Decoded as sRGB, which leaves alpha linear: RGB = specular (now linear), A = glossiness.
    TextureRef specular_glossiness_texture;
};

/// A glTF metallic-roughness material; factors are linear, textures already decoded to linear.
struct Material {
    std::string name;
    glm::vec4 base_color_factor{1.0f};
    TextureRef base_color_texture;
    float metallic_factor = 1.0f;
    float roughness_factor = 1.0f;
    glm::vec3 emissive_factor{0.0f};
    TextureRef emissive_texture;
    float emissive_strength = 1.0f;  ///< KHR_materials_emissive_strength.
    AlphaMode alpha_mode = AlphaMode::opaque;
    float alpha_cutoff = 0.5f;
    bool double_sided = false;
    bool unlit = false;  ///< KHR_materials_unlit: shows its base colour, ignores lighting.

    TextureRef metallic_roughness_texture;  ///< Linear; G = roughness, B = metallic.
    TextureRef normal_texture;              ///< Linear tangent-space normal map.
    float normal_scale = 1.0f;              ///< Scales the map's X and Y.
    TextureRef occlusion_texture;           ///< Linear; R = ambient occlusion.
    float occlusion_strength = 1.0f;        ///< occlusion = 1 + strength * (R - 1).

    float ior = 1.5f;  ///< KHR_materials_ior.

    // KHR_materials_specular.
    float specular_factor = 1.0f;
    TextureRef specular_texture;  ///< Linear; A = specular strength.
    glm::vec3 specular_color_factor{1.0f};
    TextureRef specular_color_texture;  ///< sRGB, decoded to linear.

    // KHR_materials_transmission.
    float transmission_factor = 0.0f;
    TextureRef transmission_texture;  ///< Linear; R = transmission.

    // KHR_materials_diffuse_transmission: a Lambertian BTDF that takes this share of the
    // diffuse lobe (thin: leaves, paper; or a volume's boundary); 0 = none.
    float diffuse_transmission_factor = 0.0f;
    TextureRef diffuse_transmission_texture;  ///< Linear; A = diffuse transmission.
    glm::vec3 diffuse_transmission_color_factor{1.0f};
    TextureRef diffuse_transmission_color_texture;  ///< sRGB, decoded to linear; RGB = colour.

    // KHR_materials_volume: the mesh bounds a medium that refracts and absorbs (the renderer
    // follows the real geometry, so the thickness only tells a thin wall from a solid).
    float thickness_factor = 0.0f;      ///< Mesh-space thickness; 0 = thin-walled.
    float attenuation_distance = 0.0f;  ///< World units; 0 = infinite (no absorption).
    glm::vec3 attenuation_color{1.0f};  ///< What white light turns into after that distance.
    /// True unless KHR_materials_volume gives a thickness above 0: transmission then passes
    /// through an infinitely thin wall, with no refraction of the ray.
    bool thin_walled() const { return !(thickness_factor > 0.0f); }

    /// KHR_materials_dispersion: 20 / Abbe number (>= 0; 0 = none). Only a volume (not a thin
    /// wall) disperses.
    float dispersion = 0.0f;

    // KHR_materials_clearcoat: a smooth-to-rough dielectric coat (IOR 1.5) over everything.
    float clearcoat_factor = 0.0f;
    TextureRef clearcoat_texture;  ///< Linear; R = coat weight.
    float clearcoat_roughness_factor = 0.0f;
    TextureRef clearcoat_roughness_texture;  ///< Linear; G = coat roughness.
    TextureRef clearcoat_normal_texture;     ///< Linear tangent-space normal map of the coat.
    float clearcoat_normal_scale = 1.0f;

    // KHR_materials_sheen: a layer of fibres over the base (velvet, cloth); black = none.
    glm::vec3 sheen_color_factor{0.0f};
    TextureRef sheen_color_texture;  ///< sRGB, decoded to linear; RGB = sheen colour.
    float sheen_roughness_factor = 0.0f;
    TextureRef sheen_roughness_texture;  ///< Linear; A = sheen roughness.

    // KHR_materials_iridescence: a thin film (soap bubbles, oil, anodised metal).
    float iridescence_factor = 0.0f;           ///< 0 = no film.
    TextureRef iridescence_texture;            ///< Linear; R = film weight.
    float iridescence_ior = 1.3f;              ///< The film's index of refraction (>= 1).
    float iridescence_thickness_min = 100.0f;  ///< nm, at thickness texture G = 0.
    float iridescence_thickness_max = 400.0f;  ///< nm, at G = 1 and without a texture.
    TextureRef iridescence_thickness_texture;  ///< Linear; G = thickness between the bounds.

    // KHR_materials_anisotropy: GGX lobes widened along a direction in the tangent plane.
    float anisotropy_strength = 0.0f;  ///< 0 = isotropic.
    float anisotropy_rotation = 0.0f;  ///< Radians, counter-clockwise from the tangent.
    TextureRef anisotropy_texture;     ///< Linear; RG = direction, B = strength.

    /// KHR_materials_pbrSpecularGlossiness (archived): set when the material uses it. The loader
    /// then puts its diffuse into base_color_factor and base_color_texture, metallic 0, and
    /// ignores pbrMetallicRoughness, KHR_materials_ior and KHR_materials_specular.
    std::optional<SpecularGlossiness> specular_glossiness;

    /// The KHR_* extensions this material uses that glint reads, for `glint info`.
    std::vector<std::string> extensions;
};

enum class Projection { perspective, orthographic };

/// A camera of the scene, placed in the world. to_world is rigid (the node's scale removed):
/// the camera looks down its local -Z with +Y up.
struct CameraSpec {
    std::string name;
    Projection projection = Projection::perspective;
    float yfov = 0.8f;          ///< Perspective: vertical field of view, radians.
    float aspect_ratio = 0.0f;  ///< Perspective: width / height if the file gives one, else 0.
    float xmag = 1.0f;          ///< Orthographic: half-width of the view.
    float ymag = 1.0f;          ///< Orthographic: half-height of the view.
    glm::mat4 to_world{1.0f};
};

enum class LightType { point, spot, directional };

/// A KHR_lights_punctual light in world space. intensity is candela (point, spot) or lux
/// (directional), used as radiometric W/sr and W/m^2 as the glTF sample viewer does.
struct Light {
    std::string name;
    LightType type = LightType::point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;  ///< 0 = infinite.
    float inner_cone = 0.0f;
    float outer_cone = 0.785398163f;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< Where the light points (node's -Z).
};

/// How one drawn primitive is posed, for `glint info`.
struct PrimitivePose {
    std::string mesh;  ///< "mesh M 'name'", as messages name it.
    std::size_t primitive = 0;
    std::size_t morph_targets = 0;
    std::size_t weight_sets = 0;  ///< JOINTS_n / WEIGHTS_n pairs.
    bool skinned = false;         ///< Drawn by a node with a skin (so by its joints).
};

/// What loading found, for `glint info`: counts and every part that was skipped, and why.
/// One extension a file declares, and whether glint reads it.
struct ExtensionUse {
    std::string name;
    bool required = false;  ///< Listed in extensionsRequired, not only in extensionsUsed.
    bool supported = false;
};

struct SceneStats {
    std::size_t nodes = 0;
    std::size_t meshes = 0;
    std::size_t primitives = 0;
    std::size_t instances = 0;             ///< Mesh references by nodes.
    std::vector<PrimitivePose> poses;      ///< Each primitive of each drawn mesh, once.
    std::vector<ExtensionUse> extensions;  ///< extensionsUsed, then any only in extensionsRequired.
};

/// One glTF animation, as `glint info` lists it.
struct AnimationInfo {
    std::string name;
    double duration = 0.0;  ///< Its last key's time, in seconds.
    std::size_t channels = 0;
    /// Which nodes it moves, grouped by what: "3 nodes: translation, rotation; 1 node: weights".
    std::string targets;
    std::string problem;  ///< Why it cannot be played; empty when it can.
};

/// Triangles and their vertex attributes, all in one space: the world, for the scene's own
/// geometry, or a mesh's own space, for a mesh that instances place.
struct Geometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  ///< Unit length.
    /// xyz: unit tangent along increasing u of the normal map's UV set; w = +-1, the bitangent
    /// being cross(normal, xyz) * w (glTF's convention). From TANGENT, else generated when the
    /// material has a normal map, else (0, 0, 0, 1): surface_at then picks any tangent (as it
    /// does when a hand-built scene leaves the array empty).
    std::vector<glm::vec4> tangents;
    std::vector<glm::vec2> texcoords0;
    std::vector<glm::vec2> texcoords1;
    std::vector<glm::vec4> colors;  ///< COLOR_0, linear RGBA; white when absent.

    // Per triangle.
    std::vector<glm::uvec3> triangles;  ///< Vertex indices, counter-clockwise = front.
    std::vector<uint32_t> triangle_materials;
    /// sqrt(UV area / area) for TEXCOORD_0 (x) and TEXCOORD_1 (y): UV units per unit of this
    /// geometry's space, for the ray-cone texture level of detail. 0 for degenerate triangles;
    /// may be left empty by hand-built scenes (level 0 is used then).
    std::vector<glm::vec2> triangle_uv_density;

    /// The corners of triangle i.
    Triangle triangle(std::size_t i) const {
        const glm::uvec3& t = triangles[i];
        return {positions[t.x], positions[t.y], positions[t.z]};
    }
    /// Triangle i's entry of triangle_uv_density, from its corners and UVs.
    glm::vec2 uv_densities(std::size_t i) const;
};

/// A scene: its own triangles in world space (every mesh a node draws, flattened, which keeps
/// the common case to one BVH), the meshes that instances draw, each stored once in its own
/// space, and everything else by integer index. No pointers, no ownership cycles.
struct Scene : Geometry {
    std::string source;  ///< The file it came from, for messages.

    /// Meshes stored once and drawn by `instances` (EXT_mesh_gpu_instancing), in their space.
    std::vector<Geometry> instanced_meshes;
    std::vector<Instance> instances;  ///< Each a copy of instanced_meshes[mesh] in the world.

    std::vector<Material> materials;  ///< The last one is the default material.
    std::vector<Texture> textures;
    std::vector<RgbaImage> images;  ///< Level 0 of each texture image, linear.
    /// Per image: mipmap levels 1, 2, ... down to 1x1, built at load (see image/mipmap.h).
    std::vector<std::vector<RgbaImage>> mip_levels;
    std::vector<CameraSpec> cameras;  ///< Depth-first order of the node graph.
    std::vector<Light> lights;

    Aabb bounds;
    SceneStats stats;
    std::vector<AnimationInfo> animations;  ///< The file's, whether or not one was played.
    /// KHR_materials_variants' names, in order ("" for an unnamed one), whichever was chosen.
    std::vector<std::string> variants;
    std::vector<std::string> warnings;  ///< Everything skipped, one line each.
};

/// A geometry's triangles as corner triples, the input of an accelerator.
std::vector<Triangle> geometry_triangles(const Geometry& geometry);

/// How many triangles the scene draws: its own, and every instance's.
std::size_t drawn_triangles(const Scene& scene);

/// The scene with every instance written out as world-space triangles of its own, as a scene
/// without instancing would have them (for tools that take one flat triangle array, and for
/// tests that compare the two).
Scene flattened(Scene scene);

}  // namespace glint
