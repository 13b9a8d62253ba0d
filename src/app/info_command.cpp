#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.h"
#include "base/error.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

const char* light_type(LightType t) {
    switch (t) {
        case LightType::point:
            return "point";
        case LightType::spot:
            return "spot";
        default:
            return "directional";
    }
}

const char* alpha_mode(AlphaMode m) {
    switch (m) {
        case AlphaMode::mask:
            return "MASK";
        case AlphaMode::blend:
            return "BLEND";
        default:
            return "OPAQUE";
    }
}

/// One line of what a material uses beyond constant factors, e.g.
/// "base colour tex, normal map (scale 1), ior 1.45, transmission 1 (thin-walled), double-sided".
std::string material_features(const Material& m) {
    std::vector<std::string> f;
    char buf[160];
    auto add = [&](const char* fmt, auto... args) {
        std::snprintf(buf, sizeof buf, fmt, args...);
        f.emplace_back(buf);
    };
    add("metallic %g, roughness %g", m.metallic_factor, m.roughness_factor);
    if (m.base_color_texture.texture >= 0) add("base colour tex");
    if (m.metallic_roughness_texture.texture >= 0) add("metallic-roughness tex");
    if (m.normal_texture.texture >= 0) add("normal map (scale %g)", m.normal_scale);
    if (m.occlusion_texture.texture >= 0) add("occlusion (strength %g)", m.occlusion_strength);
    if (m.emissive_factor != glm::vec3(0.0f))
        add("emissive%s x %g", m.emissive_texture.texture >= 0 ? " tex" : "", m.emissive_strength);
    if (m.ior != 1.5f) add("ior %g", m.ior);
    if (m.specular_factor != 1.0f || m.specular_texture.texture >= 0 ||
        m.specular_color_factor != glm::vec3(1.0f) || m.specular_color_texture.texture >= 0)
        add("specular %g%s, colour (%g, %g, %g)%s", m.specular_factor,
            m.specular_texture.texture >= 0 ? " tex" : "", m.specular_color_factor.r,
            m.specular_color_factor.g, m.specular_color_factor.b,
            m.specular_color_texture.texture >= 0 ? " tex" : "");
    if (m.transmission_factor > 0.0f)
        add("transmission %g%s (%s)", m.transmission_factor,
            m.transmission_texture.texture >= 0 ? " tex" : "",
            m.thin_walled() ? "thin-walled" : "volume");
    if (m.diffuse_transmission_factor > 0.0f)
        add("diffuse transmission %g%s, colour (%g, %g, %g)%s", m.diffuse_transmission_factor,
            m.diffuse_transmission_texture.texture >= 0 ? " tex" : "",
            m.diffuse_transmission_color_factor.r, m.diffuse_transmission_color_factor.g,
            m.diffuse_transmission_color_factor.b,
            m.diffuse_transmission_color_texture.texture >= 0 ? " tex" : "");
    if (!m.thin_walled()) add("thickness %g", m.thickness_factor);
    if (m.dispersion > 0.0f) add("dispersion %g", m.dispersion);
    if (m.clearcoat_factor > 0.0f)
        add("clearcoat %g%s, coat roughness %g%s%s", m.clearcoat_factor,
            m.clearcoat_texture.texture >= 0 ? " tex" : "", m.clearcoat_roughness_factor,
            m.clearcoat_roughness_texture.texture >= 0 ? " tex" : "",
            m.clearcoat_normal_texture.texture >= 0 ? ", coat normal map" : "");
    if (m.anisotropy_strength > 0.0f)
        add("anisotropy %g%s, rotation %g rad", m.anisotropy_strength,
            m.anisotropy_texture.texture >= 0 ? " tex" : "", m.anisotropy_rotation);
    if (m.iridescence_factor > 0.0f)
        add("iridescence %g%s, film ior %g, thickness %g-%g nm%s", m.iridescence_factor,
            m.iridescence_texture.texture >= 0 ? " tex" : "", m.iridescence_ior,
            m.iridescence_thickness_min, m.iridescence_thickness_max,
            m.iridescence_thickness_texture.texture >= 0 ? " tex" : "");
    if (m.sheen_color_factor != glm::vec3(0.0f))
        add("sheen (%g, %g, %g)%s, sheen roughness %g%s", m.sheen_color_factor.r,
            m.sheen_color_factor.g, m.sheen_color_factor.b,
            m.sheen_color_texture.texture >= 0 ? " tex" : "", m.sheen_roughness_factor,
            m.sheen_roughness_texture.texture >= 0 ? " tex" : "");
    if (const auto& sg = m.specular_glossiness)
        add("specular-glossiness: specular (%g, %g, %g), glossiness %g%s", sg->specular_factor.r,
            sg->specular_factor.g, sg->specular_factor.b, sg->glossiness_factor,
            sg->specular_glossiness_texture.texture >= 0 ? " tex" : "");
    if (m.alpha_mode != AlphaMode::opaque) add("%s", alpha_mode(m.alpha_mode));
    if (m.double_sided) add("double-sided");
    if (m.unlit) add("unlit");
    std::string out;
    for (const std::string& s : f) out += (out.empty() ? "" : ", ") + s;
    return out;
}

/// The extensions the file declares, one line each, e.g.
/// "    KHR_texture_basisu  required  not supported".
void print_extensions(const std::vector<ExtensionUse>& declared) {
    std::size_t required = 0, unsupported = 0, width = 0;
    for (const ExtensionUse& e : declared) {
        required += e.required;
        unsupported += !e.supported;
        width = std::max(width, e.name.size());
    }
    if (declared.empty()) {
        std::printf("  extensions  (none)\n");
        return;
    }
    std::printf("  extensions  %zu (%zu required, %zu not supported)\n", declared.size(), required,
                unsupported);
    for (const ExtensionUse& e : declared)
        std::printf("    %-*s  %-8s  %s\n", int(width), e.name.c_str(),
                    e.required ? "required" : "used", e.supported ? "supported" : "not supported");
}

bool requires_unsupported(const std::vector<ExtensionUse>& declared) {
    return std::any_of(declared.begin(), declared.end(),
                       [](const ExtensionUse& e) { return e.required && !e.supported; });
}

/// A file that needs an extension glint does not read is still described: its extensions are
/// the answer its user is looking for. Returns false for a file that failed for another reason.
bool describe_unloadable(const std::filesystem::path& file) {
    std::vector<ExtensionUse> declared;
    try {
        declared = gltf_extensions(file);
    } catch (const Error&) {
        return false;
    }
    if (!requires_unsupported(declared)) return false;
    std::printf("%s\n", file.string().c_str());
    print_extensions(declared);
    for (const ExtensionUse& e : declared)
        if (e.required && !e.supported)
            std::printf("  cannot render: required extension %s is not supported\n",
                        e.name.c_str());
    return true;
}

}  // namespace

void add_info_options(CLI::App& info, InfoArgs& i) {
    info.add_option("scene", i.scene, "The .gltf or .glb file")->required();
    info.add_option("--scene", i.scene_index, "glTF scene index")->check(CLI::NonNegativeNumber);
}

int run_info(const InfoArgs& args) {
    Scene scene;
    try {
        scene = load_gltf(args.scene, {.scene = args.scene_index,
                                       .anim_time = {},
                                       .animation = {},
                                       .variant = {},
                                       .memory_budget = 0});
    } catch (const Error&) {
        if (describe_unloadable(args.scene)) return 0;
        throw;
    }
    const SceneStats& s = scene.stats;
    std::printf("%s\n", scene.source.c_str());
    std::printf("  nodes       %zu\n", s.nodes);
    std::printf("  meshes      %zu (%zu primitives, %zu instances)\n", s.meshes, s.primitives,
                s.instances);
    for (const PrimitivePose& p : s.poses)
        if (p.morph_targets > 0 || p.weight_sets > 0)
            std::printf(
                "    %s primitive %zu: %zu morph targets, %s\n", p.mesh.c_str(), p.primitive,
                p.morph_targets,
                p.skinned ? ("skinned (" + std::to_string(p.weight_sets) + " weight sets)").c_str()
                : p.weight_sets > 0 ? "has joints and weights but no node skins it"
                                    : "not skinned");
    std::printf("  triangles   %zu\n", drawn_triangles(scene));
    std::printf("  vertices    %zu\n", scene.positions.size());
    if (!scene.instances.empty()) {
        std::size_t stored = 0, vertices = 0;
        for (const Geometry& mesh : scene.instanced_meshes) {
            stored += mesh.triangles.size();
            vertices += mesh.positions.size();
        }
        std::printf(
            "  instancing  %zu instances of %zu meshes (%zu triangles, %zu vertices, "
            "stored once)\n",
            scene.instances.size(), scene.instanced_meshes.size(), stored, vertices);
    }
    print_extensions(s.extensions);
    std::printf("  materials   %zu\n", scene.materials.size() - 1);
    for (std::size_t i = 0; i + 1 < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        std::printf("    %zu: '%s' %s\n", i, m.name.c_str(), material_features(m).c_str());
    }
    std::printf("  textures    %zu (%zu images decoded)\n", scene.textures.size(),
                scene.images.size());
    std::printf("  cameras     %zu\n", scene.cameras.size());
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        const CameraSpec& c = scene.cameras[i];
        if (c.projection == Projection::perspective)
            std::printf(
                "    %zu: '%s' perspective, yfov %.4f rad%s\n", i, c.name.c_str(), c.yfov,
                c.aspect_ratio > 0 ? (", aspect " + std::to_string(c.aspect_ratio)).c_str() : "");
        else
            std::printf("    %zu: '%s' orthographic, xmag %g, ymag %g\n", i, c.name.c_str(), c.xmag,
                        c.ymag);
    }
    std::printf("  lights      %zu\n", scene.lights.size());
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        std::printf("    %zu: '%s' %s, intensity %g\n", i, l.name.c_str(), light_type(l.type),
                    l.intensity);
    }
    std::printf("  animations  %zu\n", scene.animations.size());
    for (std::size_t i = 0; i < scene.animations.size(); ++i) {
        const AnimationInfo& a = scene.animations[i];
        if (a.problem.empty())
            std::printf("    %zu: '%s' %g s, %zu channel%s, %s\n", i, a.name.c_str(), a.duration,
                        a.channels, a.channels == 1 ? "" : "s",
                        a.targets.empty() ? "no targets" : a.targets.c_str());
        else
            std::printf("    %zu: '%s' cannot be played: %s\n", i, a.name.c_str(),
                        a.problem.c_str());
    }
    std::printf("  variants    %zu\n", scene.variants.size());
    for (std::size_t i = 0; i < scene.variants.size(); ++i)
        std::printf("    %zu: '%s'\n", i, scene.variants[i].c_str());
    if (scene.bounds.empty()) {
        std::printf("  bounds      (empty)\n");
    } else {
        const auto& b = scene.bounds;
        std::printf("  bounds      (%g, %g, %g) - (%g, %g, %g)\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x,
                    b.hi.y, b.hi.z);
    }
    std::printf("  skipped     %zu\n", scene.warnings.size());
    for (const std::string& w : scene.warnings) std::printf("    %s\n", w.c_str());
    return 0;
}

}  // namespace glint
