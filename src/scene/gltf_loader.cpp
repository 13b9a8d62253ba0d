#include "scene/gltf_loader.h"

#include <algorithm>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <set>
#include <sstream>

#include "scene/gltf_context.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_meshes.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
using gltf::Context;

/// Extensions glint understands; any other in extensionsRequired is an error.
/// KHR_materials_specular is accepted because the direct shader is purely diffuse anyway.
const std::set<std::string> supported_extensions = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_specular",
    "KHR_mesh_quantization", "KHR_texture_transform"};

/// tinygltf image callback: keep the encoded bytes, so that decoding happens in image_io with
/// OpenImageIO (one library for every image) and only for images a material really uses.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

/// The first line of a tinygltf message, without its trailing newline.
std::string first_line(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    return line;
}

bool starts_with_glb_magic(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && std::equal(magic, magic + 4, "glTF");
}

tinygltf::Model parse(const fs::path& file, std::vector<std::string>& warnings) {
    std::error_code ec;
    if (!fs::exists(file, ec)) throw Error(file.string() + ": no such file");
    if (fs::is_directory(file, ec))
        throw Error(file.string() + ": is a directory, not a glTF file");
    tinygltf::TinyGLTF reader;
    reader.SetImageLoader(keep_encoded_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = starts_with_glb_magic(file)
                        ? reader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                        : reader.LoadASCIIFromFile(&model, &err, &warn, file.string());
    if (!ok || !err.empty()) {
        std::string msg = first_line(err);
        if (msg.empty()) msg = "not a valid glTF file";
        throw Error(file.string() + ": " + msg);
    }
    std::istringstream lines(warn);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty()) warnings.push_back(file.string() + ": " + line);
    return model;
}

void check_extensions(const Context& ctx) {
    for (const std::string& ext : ctx.model.extensionsRequired)
        if (!supported_extensions.count(ext))
            ctx.fail("required extension " + ext + " is not supported");
    for (const std::string& ext : ctx.model.extensionsUsed)
        if (!supported_extensions.count(ext))
            ctx.warn("extension " + ext + " is not supported; ignored");
}

/// The node's local transform: its matrix, or T * R * S.
glm::mat4 local_transform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::dmat4 m = glm::make_mat4(node.matrix.data());  // glTF matrices are column-major.
        return glm::mat4(m);
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (node.translation.size() == 3)
        t = glm::translate(glm::dmat4(1.0), glm::make_vec3(node.translation.data()));
    if (node.rotation.size() == 4) {
        const auto& q = node.rotation;  // glTF stores x, y, z, w.
        r = glm::mat4_cast(glm::normalize(glm::dquat(q[3], q[0], q[1], q[2])));
    }
    if (node.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::make_vec3(node.scale.data()));
    return glm::mat4(t * r * s);
}

/// The transform without scale or shear: orthonormal axes (Gram-Schmidt from -Z and +Y, so the
/// view direction is kept exactly) and the translation.
glm::mat4 rigid(const glm::mat4& m) {
    const glm::vec3 back = glm::normalize(glm::vec3(m[2]));
    glm::vec3 up = glm::vec3(m[1]);
    up = glm::normalize(up - glm::dot(up, back) * back);
    const glm::vec3 right = glm::cross(up, back);
    return glm::mat4(glm::vec4(right, 0), glm::vec4(up, 0), glm::vec4(back, 0), m[3]);
}

CameraSpec make_camera(const Context& ctx, const tinygltf::Node& node, const glm::mat4& world) {
    const tinygltf::Camera& cam = ctx.model.cameras[node.camera];
    const std::string who = "camera " + std::to_string(node.camera);
    CameraSpec out;
    out.name = !node.name.empty() ? node.name : cam.name;
    out.to_world = rigid(world);
    if (cam.type == "orthographic") {
        out.projection = Projection::orthographic;
        out.xmag = float(cam.orthographic.xmag);
        out.ymag = float(cam.orthographic.ymag);
        if (!(out.xmag != 0.0f && out.ymag != 0.0f && std::isfinite(out.xmag) &&
              std::isfinite(out.ymag)))
            ctx.fail(who + ": orthographic xmag and ymag must be finite and non-zero");
    } else {
        out.yfov = float(cam.perspective.yfov);
        out.aspect_ratio = float(cam.perspective.aspectRatio);
        if (!(out.yfov > 0.0f && out.yfov < 3.14159f))
            ctx.fail(who + ": perspective yfov " + std::to_string(out.yfov) +
                     " must lie in (0, pi)");
        if (!(out.aspect_ratio >= 0.0f) || !std::isfinite(out.aspect_ratio))
            ctx.fail(who + ": aspectRatio must be positive");
    }
    return out;
}

Light make_light(const Context& ctx, int index, const glm::mat4& world) {
    if (index < 0 || std::size_t(index) >= ctx.model.lights.size())
        ctx.fail("KHR_lights_punctual light " + std::to_string(index) + " does not exist");
    const tinygltf::Light& l = ctx.model.lights[index];
    Light out;
    out.name = l.name;
    if (l.type == "directional")
        out.type = LightType::directional;
    else if (l.type == "spot")
        out.type = LightType::spot;
    else if (l.type == "point")
        out.type = LightType::point;
    else
        ctx.fail("light " + std::to_string(index) + ": unknown type '" + l.type + "'");
    if (l.color.size() == 3) out.color = {l.color[0], l.color[1], l.color[2]};
    out.intensity = float(l.intensity);
    out.range = float(l.range);
    out.inner_cone = float(l.spot.innerConeAngle);
    out.outer_cone = float(l.spot.outerConeAngle);
    out.position = glm::vec3(world[3]);
    out.direction = glm::normalize(-glm::vec3(world[2]));
    return out;
}

/// Appends one instance of a decoded mesh, transformed to world space.
void add_instance(Scene& scene, const std::vector<gltf::PrimitiveData>& mesh,
                  const glm::mat4& world) {
    const glm::mat3 linear(world);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    // A mirroring transform turns counter-clockwise into clockwise (glTF 3.7.4): swap corners
    // so that the stored winding keeps meaning "front".
    const bool mirrored = glm::determinant(linear) < 0.0f;
    const uint32_t default_material = uint32_t(scene.materials.size() - 1);
    for (const gltf::PrimitiveData& p : mesh) {
        const uint32_t base = uint32_t(scene.positions.size());
        for (std::size_t i = 0; i < p.positions.size(); ++i) {
            const glm::vec3 pos = glm::vec3(world * glm::vec4(p.positions[i], 1.0f));
            scene.positions.push_back(pos);
            scene.bounds.extend(pos);
            scene.texcoords0.push_back(p.texcoords0.empty() ? glm::vec2(0) : p.texcoords0[i]);
            scene.texcoords1.push_back(p.texcoords1.empty() ? scene.texcoords0.back()
                                                            : p.texcoords1[i]);
            scene.colors.push_back(p.colors.empty() ? glm::vec4(1) : p.colors[i]);
            scene.normals.push_back(p.has_normals ? normal_matrix * p.normals[i] : glm::vec3(0));
        }
        const uint32_t material =
            p.material >= 0 && std::size_t(p.material) < scene.materials.size() - 1
                ? uint32_t(p.material)
                : default_material;
        for (glm::uvec3 t : p.triangles) {
            t += base;
            if (mirrored) std::swap(t.y, t.z);
            scene.triangles.push_back(t);
            scene.triangle_materials.push_back(material);
            if (!p.has_normals) {
                // Flat normals, computed after the transform (glTF 3.7.2.1).
                const glm::vec3 n = glm::cross(scene.positions[t.y] - scene.positions[t.x],
                                               scene.positions[t.z] - scene.positions[t.x]);
                scene.normals[t.x] = scene.normals[t.y] = scene.normals[t.z] = n;
            }
        }
        for (std::size_t i = base; i < scene.normals.size(); ++i) {
            const float len = glm::length(scene.normals[i]);
            scene.normals[i] =
                len > 0.0f && std::isfinite(len) ? scene.normals[i] / len : glm::vec3(0);
        }
    }
}

/// Walks the chosen scene depth-first (roots in order, children in order), instancing meshes
/// and collecting cameras and lights in that order.
void walk_nodes(const Context& ctx, const std::vector<int>& roots, Scene& scene) {
    const auto& model = ctx.model;
    std::vector<std::vector<gltf::PrimitiveData>> meshes(model.meshes.size());
    std::vector<bool> decoded(model.meshes.size(), false);
    std::vector<bool> visited(model.nodes.size(), false);
    std::set<int> meshes_used;
    struct Item {
        int node;
        glm::mat4 parent;
    };
    std::vector<Item> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::mat4(1)});
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (item.node < 0 || std::size_t(item.node) >= model.nodes.size())
            ctx.fail("node " + std::to_string(item.node) + " does not exist");
        if (visited[item.node])
            ctx.fail("node " + std::to_string(item.node) +
                     " is reached twice (the node graph has a cycle or a node with two parents)");
        visited[item.node] = true;
        ++scene.stats.nodes;
        const tinygltf::Node& node = model.nodes[item.node];
        const glm::mat4 world = item.parent * local_transform(node);
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model.meshes.size())
                ctx.fail("node " + std::to_string(item.node) + ": mesh " +
                         std::to_string(node.mesh) + " does not exist");
            if (!decoded[node.mesh]) {
                meshes[node.mesh] = gltf::decode_mesh(ctx, node.mesh);
                decoded[node.mesh] = true;
                scene.stats.primitives += meshes[node.mesh].size();
            }
            meshes_used.insert(node.mesh);
            ++scene.stats.instances;
            add_instance(scene, meshes[node.mesh], world);
        }
        if (node.camera >= 0) {
            if (std::size_t(node.camera) >= model.cameras.size())
                ctx.fail("node " + std::to_string(item.node) + ": camera " +
                         std::to_string(node.camera) + " does not exist");
            scene.cameras.push_back(make_camera(ctx, node, world));
        }
        if (auto ext = node.extensions.find("KHR_lights_punctual");
            ext != node.extensions.end() && ext->second.Has("light"))
            scene.lights.push_back(
                make_light(ctx, ext->second.Get("light").GetNumberAsInt(), world));
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
            stack.push_back({*it, world});
    }
    scene.stats.meshes = meshes_used.size();
}

/// The root nodes to render: the requested scene, the default scene, or (for a file without
/// scenes) every node that is nobody's child.
std::vector<int> scene_roots(const Context& ctx, int requested) {
    const auto& model = ctx.model;
    if (requested >= 0) {
        if (std::size_t(requested) >= model.scenes.size())
            ctx.fail("scene " + std::to_string(requested) + " does not exist (the file has " +
                     std::to_string(model.scenes.size()) + ")");
        return model.scenes[requested].nodes;
    }
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (std::size_t(s) >= model.scenes.size())
            ctx.fail("default scene " + std::to_string(s) + " does not exist");
        return model.scenes[s].nodes;
    }
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
        for (int c : n.children)
            if (c >= 0 && std::size_t(c) < is_child.size()) is_child[c] = true;
    std::vector<int> roots;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
        if (!is_child[i]) roots.push_back(int(i));
    return roots;
}

}  // namespace

Scene load_gltf(const fs::path& file, const LoadOptions& options) {
    Scene scene;
    scene.source = file.string();
    const tinygltf::Model model = parse(file, scene.warnings);
    const Context ctx{model, file.string(), scene.warnings};
    check_extensions(ctx);
    gltf::load_materials(ctx, scene);
    walk_nodes(ctx, scene_roots(ctx, options.scene), scene);
    if (scene.triangles.empty()) ctx.warn("the scene has no triangles to render");
    return scene;
}

}  // namespace glint
