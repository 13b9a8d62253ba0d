#include "scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <map>
#include <set>

#include "base/memory.h"
#include "base/parallel_for.h"
#include "geometry/transform.h"
#include "scene/gltf_animation.h"
#include "scene/gltf_attribute_types.h"
#include "scene/gltf_context.h"
#include "scene/gltf_extensions.h"
#include "scene/gltf_file.h"
#include "scene/gltf_instancing.h"
#include "scene/gltf_json.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_meshes.h"
#include "scene/gltf_nodes.h"
#include "scene/gltf_textures.h"
#include "scene/gltf_variants.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
using gltf::Context;
using gltf::local_transform;
using gltf::number;

/// Warns once about each unsupported extension the file uses (read_model has refused the
/// required ones).
void warn_unsupported_extensions(const Context& ctx) {
    std::set<std::string> seen;
    for (const std::string& ext : ctx.model.extensionsUsed)
        if (seen.insert(ext).second && !gltf::is_supported_extension(ext))
            ctx.warn("extension " + ext + " is not supported; ignored");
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
        for (const auto& [key, mag] : {std::pair{"xmag", out.xmag}, std::pair{"ymag", out.ymag}}) {
            if (!(mag != 0.0f && std::isfinite(mag)))
                ctx.fail(who + ": orthographic " + key + " " + number(mag) +
                         " must be finite and non-zero");
            // Valid glTF, and rendered as written: the view is mirrored along that axis.
            if (mag < 0.0f)
                ctx.warn(who + ": orthographic " + key + " " + number(mag) +
                         " is negative, which mirrors the view (glTF: it should not be)");
        }
    } else {
        out.yfov = float(cam.perspective.yfov);
        // tinygltf reads a missing aspectRatio as 0 (and an explicit 0 the same way): the
        // output's own ratio is used then.
        out.aspect_ratio = float(cam.perspective.aspectRatio);
        if (!(out.yfov > 0.0f && out.yfov < 3.14159f))
            ctx.fail(who + ": perspective yfov " + number(out.yfov) + " must lie in (0, pi)");
        if (!(out.aspect_ratio >= 0.0f) || !std::isfinite(out.aspect_ratio))
            ctx.fail(who + ": perspective aspectRatio " + number(out.aspect_ratio) +
                     " must be positive");
    }
    return out;
}

/// The light that `ref`, a node's KHR_lights_punctual "light" value, names, placed at `world`.
Light make_light(const Context& ctx, const tinygltf::Value& ref, const glm::mat4& world) {
    if (!ref.IsNumber()) ctx.fail("KHR_lights_punctual: light is not a number");
    const std::optional<std::size_t> index =
        gltf::index_below(ref, double(ctx.model.lights.size()));
    if (!index)
        ctx.fail("KHR_lights_punctual light " + number(ref.GetNumberAsDouble()) +
                 " does not exist");
    const tinygltf::Light& l = ctx.model.lights[*index];
    Light out;
    out.name = l.name;
    if (l.type == "directional")
        out.type = LightType::directional;
    else if (l.type == "spot")
        out.type = LightType::spot;
    else if (l.type == "point")
        out.type = LightType::point;
    else
        ctx.fail("light " + std::to_string(*index) + ": unknown type '" + l.type + "'");
    if (l.color.size() == 3) out.color = {l.color[0], l.color[1], l.color[2]};
    out.intensity = float(l.intensity);
    out.range = float(l.range);
    out.inner_cone = float(l.spot.innerConeAngle);
    out.outer_cone = float(l.spot.outerConeAngle);
    out.position = glm::vec3(world[3]);
    out.direction = glm::normalize(-glm::vec3(world[2]));
    return out;
}

/// One drawing of a mesh: which, where, by which node (whose morph weights it takes) and with
/// which skin (-1: none; then `world` places the skinned result, glTF ignoring the node's own).
/// With EXT_mesh_gpu_instancing, the mesh is stored once and drawn at world x each instance's
/// transform.
struct Placement {
    int mesh;
    glm::mat4 world;
    int node;
    int skin;
    std::vector<glm::mat4> instances;  ///< Empty: written into the scene's own triangles.
    bool instanced() const { return !instances.empty(); }
};

/// What an instance costs beyond its mesh, an upper estimate: its transform here and in the
/// scene (2 x 68), and in the accelerator its inverse and ids (72), its tree nodes (64) and the
/// build's boxes (76).
constexpr uint64_t instance_bytes = 384;

/// Sizes the scene's arrays for every placement at once (each allocated once, at its size):
/// its own for the placements it flattens, and a mesh of its own for each instanced one. Refuses
/// a geometry past 2^32 vertices (its indices are 32-bit) or a scene past the memory there is:
/// shared meshes and instancing let a small file ask for more than any machine holds.
void size_geometry(const Context& ctx, const std::vector<Placement>& placements,
                   const std::vector<std::vector<gltf::PrimitiveData>>& meshes, std::size_t budget,
                   Scene& scene) {
    // Per vertex: position, normal, tangent, two UV sets and a colour; per triangle: corners,
    // material and UV density.
    constexpr uint64_t vertex_bytes = 12 + 12 + 16 + 8 + 8 + 16, triangle_bytes = 12 + 4 + 8;
    auto resize = [](Geometry& g, uint64_t vertices, uint64_t triangles) {
        for (auto* v : {&g.texcoords0, &g.texcoords1}) v->resize(std::size_t(vertices));
        for (auto* v : {&g.colors, &g.tangents}) v->resize(std::size_t(vertices));
        g.positions.resize(std::size_t(vertices));
        g.normals.resize(std::size_t(vertices));
        g.triangles.resize(std::size_t(triangles));
        g.triangle_materials.resize(std::size_t(triangles));
        g.triangle_uv_density.resize(std::size_t(triangles));
    };
    uint64_t vertices = 0, triangles = 0, bytes = 0, instances = 0;
    std::vector<std::pair<uint64_t, uint64_t>> instanced;  // Vertices, triangles of each.
    for (const Placement& p : placements) {
        uint64_t v = 0, t = 0;
        for (const gltf::PrimitiveData& prim : meshes[std::size_t(p.mesh)]) {
            v += prim.positions.size();
            t += prim.triangles.size();
        }
        bytes += v * vertex_bytes + t * triangle_bytes;
        if (p.instanced()) {
            instanced.push_back({v, t});
            instances += p.instances.size();
            if (v > std::numeric_limits<uint32_t>::max())
                ctx.fail("mesh " + std::to_string(p.mesh) + " has " + std::to_string(v) +
                         " vertices, more than the 2^32 glint indexes");
        } else {
            vertices += v;
            triangles += t;
        }
    }
    if (vertices > std::numeric_limits<uint32_t>::max())
        ctx.fail("the flattened scene would have " + std::to_string(vertices) +
                 " vertices, more than the 2^32 glint indexes");
    bytes += instances * instance_bytes;
    const uint64_t available = budget > 0 ? budget : available_memory();
    if (available > 0 && bytes > available)
        ctx.fail("the scene needs " + std::to_string(bytes >> 20) + " MiB (" +
                 std::to_string(triangles) + " triangles, " + std::to_string(instances) +
                 " instances), and only " + std::to_string(available >> 20) +
                 " MiB of memory are available");
    resize(scene, vertices, triangles);
    scene.instanced_meshes.resize(instanced.size());
    for (std::size_t m = 0; m < instanced.size(); ++m)
        resize(scene.instanced_meshes[m], instanced[m].first, instanced[m].second);
    scene.instances.resize(std::size_t(instances));
}

/// Where a placement's vertices and triangles start in its geometry (the scene's own, or for
/// an instanced placement its mesh, from 0), and where its instances start.
struct Slot {
    std::size_t vertex = 0, triangle = 0;
    std::size_t mesh = 0, instance = 0;  ///< Instanced placements only.
};

/// Writes a decoded mesh, transformed by `world`, into a geometry's arrays from `slot` on;
/// returns the bounds of its triangles. `materials` counts the scene's, the default last.
Aabb write_mesh(Geometry& scene, std::size_t materials, Slot slot,
                const std::vector<gltf::PrimitiveData>& mesh, const glm::mat4& world) {
    // A mirroring transform turns counter-clockwise into clockwise (glTF 3.7.4): swap corners
    // so that the stored winding keeps meaning "front".
    const VertexTransform map(world);
    const uint32_t default_material = uint32_t(materials - 1);
    Aabb bounds;
    for (const gltf::PrimitiveData& p : mesh) {
        const uint32_t base = uint32_t(slot.vertex);
        const std::size_t vertices = p.positions.size();
        for (std::size_t i = 0; i < vertices; ++i) {
            const std::size_t v = base + i;
            scene.positions[v] = map.point(p.positions[i]);
            scene.texcoords0[v] = p.texcoords0.empty() ? glm::vec2(0) : p.texcoords0[i];
            scene.texcoords1[v] = p.texcoords1.empty() ? scene.texcoords0[v] : p.texcoords1[i];
            scene.colors[v] = p.colors.empty() ? glm::vec4(1) : p.colors[i];
            // Normalised below, after flat normals have been made from the moved corners.
            scene.normals[v] = p.has_normals ? map.normals * p.normals[i] : glm::vec3(0);
            scene.tangents[v] =
                p.tangents.empty() ? glm::vec4(0, 0, 0, 1) : map.tangent(p.tangents[i]);
        }
        const uint32_t material = p.material >= 0 && std::size_t(p.material) < materials - 1
                                      ? uint32_t(p.material)
                                      : default_material;
        for (glm::uvec3 t : p.triangles) {
            // A skin mirrors a triangle where its blend mirrors most of the corners.
            const bool skin_mirrored =
                !p.mirrored.empty() && p.mirrored[t.x] + p.mirrored[t.y] + p.mirrored[t.z] >= 2;
            t += base;
            if (map.mirrored != skin_mirrored) std::swap(t.y, t.z);
            // The bounds are those of the triangles: vertices no triangle uses (such as the
            // non-finite ones whose triangles were dropped) do not count.
            for (int k = 0; k < 3; ++k) bounds.extend(scene.positions[t[k]]);
            const std::size_t tri = slot.triangle++;
            scene.triangles[tri] = t;
            scene.triangle_materials[tri] = material;
            scene.triangle_uv_density[tri] = scene.uv_densities(tri);
            if (!p.has_normals) {
                // Flat normals, computed after the transform (glTF 3.7.2.1).
                const glm::vec3 n = glm::cross(scene.positions[t.y] - scene.positions[t.x],
                                               scene.positions[t.z] - scene.positions[t.x]);
                scene.normals[t.x] = scene.normals[t.y] = scene.normals[t.z] = n;
            }
        }
        for (std::size_t i = base; i < base + vertices; ++i) {
            const float len = glm::length(scene.normals[i]);
            scene.normals[i] =
                len > 0.0f && std::isfinite(len) ? scene.normals[i] / len : glm::vec3(0);
        }
        slot.vertex += vertices;
    }
    return bounds;
}

bool is_skinned(const std::vector<gltf::PrimitiveData>& mesh) {
    return std::any_of(mesh.begin(), mesh.end(),
                       [](const gltf::PrimitiveData& p) { return p.influences.per_vertex > 0; });
}

/// The mesh as placement `p` poses it: morphed by its node's weights, then skinned by `joints`
/// (glTF 3.7.3.3's order), still to be placed at p.world.
std::vector<gltf::PrimitiveData> posed(const Context& ctx, const Placement& p,
                                       const std::vector<gltf::PrimitiveData>& mesh,
                                       const std::vector<glm::mat4>& joints) {
    std::vector<gltf::PrimitiveData> out = mesh;
    for (gltf::PrimitiveData& prim : out) {
        if (!prim.targets.empty())
            gltf::apply_morph(prim.targets, gltf::morph_weights(ctx, p.node, prim.targets.size()),
                              prim.positions, prim.normals, prim.tangents);
        if (p.skin >= 0 && prim.influences.per_vertex > 0)
            gltf::apply_skin(
                ctx, prim.influences, joints, p.skin,
                gltf::mesh_name(ctx.model, p.mesh) + " primitive " + std::to_string(prim.primitive),
                prim.positions, prim.normals, prim.tangents, prim.mirrored);
    }
    return out;
}

/// What places one drawing's vertices: its transform, its morph weights (per primitive with
/// targets) and its skin's joint matrices. Equal inputs give equal vertices, bit for bit, so a
/// later pose with the same inputs keeps the vertices it has.
struct PoseInputs {
    glm::mat4 world{1.0f};
    std::vector<float> weights;
    std::vector<glm::mat4> joints;
    bool operator==(const PoseInputs&) const = default;
};

/// The flattened geometry of every placement: where each sits, what posed it and its bounds.
struct Flattened {
    std::vector<Slot> slots;
    std::vector<PoseInputs> inputs;
    std::vector<Aabb> bounds;
    std::size_t placed = 0;  ///< How many placements the last pose wrote.
};

/// Writes every placement into the scene, posing those whose mesh morphs or is skinned, and
/// only those whose pose inputs differ from `flat`'s (all of them when `flat` is empty: the
/// first pose). Each skin's joint matrices are computed once, however many nodes and
/// instances use it.
void place_all(const Context& ctx, const std::vector<Placement>& placements,
               const std::vector<std::vector<gltf::PrimitiveData>>& meshes, Flattened& flat,
               Scene& scene) {
    const bool first = flat.slots.empty();
    if (first) {
        Slot next;
        for (const Placement& p : placements) {
            if (p.instanced()) {
                flat.slots.push_back({0, 0, next.mesh++, next.instance});
                next.instance += p.instances.size();
                continue;
            }
            flat.slots.push_back(next);
            for (const gltf::PrimitiveData& prim : meshes[std::size_t(p.mesh)]) {
                next.vertex += prim.positions.size();
                next.triangle += prim.triangles.size();
            }
        }
        flat.inputs.resize(placements.size());
        flat.bounds.resize(placements.size());
    }
    const bool any_skin = std::any_of(placements.begin(), placements.end(),
                                      [](const Placement& p) { return p.skin >= 0; });
    // Joints are nodes anywhere in the file, in or out of the rendered scene.
    const std::vector<glm::mat4> worlds =
        any_skin ? gltf::world_transforms(ctx) : std::vector<glm::mat4>{};
    std::map<int, std::vector<glm::mat4>> joints;
    const std::vector<glm::mat4> unskinned;
    // What poses each placement, in order (cheap); then the placements whose inputs changed
    // are written, in parallel: each into its own slots.
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < placements.size(); ++i) {
        const Placement& p = placements[i];
        if (p.skin >= 0 && !joints.count(p.skin))
            joints[p.skin] = gltf::joint_matrices(ctx, p.skin, worlds);
        // An instanced mesh is stored in its own space: only its instances move with the node.
        PoseInputs in{p.instanced() ? glm::mat4(1.0f) : p.world,
                      {},
                      p.skin >= 0 ? joints[p.skin] : unskinned};
        for (const gltf::PrimitiveData& prim : meshes[std::size_t(p.mesh)])
            if (!prim.targets.empty()) {
                const std::vector<float> w = gltf::morph_weights(ctx, p.node, prim.targets.size());
                in.weights.insert(in.weights.end(), w.begin(), w.end());
            }
        if (first || !(in == flat.inputs[i])) {
            flat.inputs[i] = std::move(in);
            changed.push_back(i);
        }
    }
    // Warnings and errors are kept per placement and reported in placement order, so that
    // they do not depend on which thread finished first.
    std::vector<std::vector<std::string>> warnings(changed.size());
    std::vector<std::exception_ptr> errors(changed.size());
    parallel_for_index(int(changed.size()), hardware_threads(), [&](int k) {
        const std::size_t i = changed[std::size_t(k)];
        const Placement& p = placements[i];
        const auto& mesh = meshes[std::size_t(p.mesh)];
        const PoseInputs& in = flat.inputs[i];
        const Context local{ctx.model, ctx.file, warnings[std::size_t(k)]};
        try {
            const bool morphs = std::any_of(in.weights.begin(), in.weights.end(),
                                            [](float x) { return x != 0.0f; });
            const Slot& slot = flat.slots[i];
            Geometry& geometry = p.instanced() ? scene.instanced_meshes[slot.mesh] : scene;
            const std::size_t materials = scene.materials.size();
            flat.bounds[i] = p.skin >= 0 || morphs
                                 ? write_mesh(geometry, materials, slot,
                                              posed(local, p, mesh, in.joints), in.world)
                                 : write_mesh(geometry, materials, slot, mesh, in.world);
        } catch (...) {
            errors[std::size_t(k)] = std::current_exception();
        }
    });
    for (std::size_t k = 0; k < changed.size(); ++k) {
        for (std::string& w : warnings[k]) ctx.warnings.push_back(std::move(w));
        if (errors[k]) std::rethrow_exception(errors[k]);
    }
    flat.placed = changed.size();
    // Instances are placed at every pose (one matrix each); the bounds are those of their
    // meshes' boxes moved there.
    scene.bounds = Aabb{};
    for (std::size_t i = 0; i < placements.size(); ++i) {
        const Placement& p = placements[i];
        if (!p.instanced()) {
            scene.bounds.extend(flat.bounds[i]);
            continue;
        }
        const Slot& slot = flat.slots[i];
        for (std::size_t k = 0; k < p.instances.size(); ++k) {
            const glm::mat4 to_world = p.world * p.instances[k];
            scene.instances[slot.instance + k] = {uint32_t(slot.mesh), to_world};
            scene.bounds.extend(transform_box(to_world, flat.bounds[i]));
        }
    }
}

/// What `glint info` says of each used mesh's primitives: morph targets, weight sets, skinned.
void describe_poses(const tinygltf::Model& model, const std::vector<Placement>& placements,
                    const std::vector<std::vector<gltf::PrimitiveData>>& meshes,
                    SceneStats& stats) {
    std::set<int> skinned, seen;
    for (const Placement& p : placements)
        if (p.skin >= 0) skinned.insert(p.mesh);
    for (const Placement& p : placements) {
        if (!seen.insert(p.mesh).second) continue;
        for (const gltf::PrimitiveData& prim : meshes[std::size_t(p.mesh)])
            stats.poses.push_back({gltf::mesh_name(model, p.mesh), prim.primitive,
                                   prim.targets.size(), prim.influences.per_vertex / 4,
                                   skinned.count(p.mesh) > 0});
    }
}

/// Why `node`, already reached from reached_from[node], must not be reached again from
/// `parent` (root = -1 for a root node): glTF's nodes form disjoint trees (glTF 3.5.1).
std::string node_graph_error(const std::vector<int>& reached_from, int node, int parent) {
    const std::string who = "node " + std::to_string(node);
    if (parent == node) return who + " is its own child (the node graph has a cycle)";
    // The first parents lead back to a root, so this walk ends.
    for (int up = parent; up >= 0; up = reached_from[up])
        if (up == node)
            return who + " is its own ancestor (the node graph has a cycle through node " +
                   std::to_string(parent) + ")";
    const int first = reached_from[node];
    if (first >= 0 && parent >= 0)
        return who + " has two parents, nodes " + std::to_string(first) + " and " +
               std::to_string(parent) + " (glTF allows one)";
    if (first < 0 && parent < 0) return who + " is listed twice among the scene's root nodes";
    return who + " is a root node of the scene and also a child of node " +
           std::to_string(std::max(first, parent));
}

/// Each mesh of the file decoded once, when first drawn, and kept for later poses.
struct MeshCache {
    std::vector<std::vector<gltf::PrimitiveData>> meshes;
    std::vector<bool> decoded;
};

/// Walks the chosen scene depth-first (roots in order, children in order), instancing meshes
/// and collecting cameras and lights in that order.
void walk_nodes(const Context& ctx, const std::vector<int>& roots, std::size_t memory_budget,
                MeshCache& cache, Flattened& flat, Scene& scene) {
    const auto& model = ctx.model;
    auto& meshes = cache.meshes;
    auto& decoded = cache.decoded;
    meshes.resize(model.meshes.size());
    decoded.resize(model.meshes.size(), false);
    // The parent each node was first reached from: unvisited, or a root (no parent).
    constexpr int unvisited = -2, root = -1;
    std::vector<int> reached_from(model.nodes.size(), unvisited);
    std::set<int> meshes_used;
    std::vector<Placement> placements;
    struct Item {
        int node;
        int parent_node;  ///< root for the scene's root nodes.
        glm::mat4 parent;
    };
    std::vector<Item> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
        stack.push_back({*it, root, glm::mat4(1)});
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (item.node < 0 || std::size_t(item.node) >= model.nodes.size())
            ctx.fail((item.parent_node == root
                          ? "scene: root node "
                          : "node " + std::to_string(item.parent_node) + ": child node ") +
                     std::to_string(item.node) + " does not exist");
        if (reached_from[item.node] != unvisited)
            ctx.fail(node_graph_error(reached_from, item.node, item.parent_node));
        reached_from[item.node] = item.parent_node;
        ++scene.stats.nodes;
        const tinygltf::Node& node = model.nodes[item.node];
        const glm::mat4 world = item.parent * local_transform(node);
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model.meshes.size())
                ctx.fail("node " + std::to_string(item.node) + ": mesh " +
                         std::to_string(node.mesh) + " does not exist");
            if (!decoded[node.mesh]) {
                meshes[node.mesh] = gltf::decode_mesh(ctx, node.mesh, scene.materials);
                decoded[node.mesh] = true;
            }
            if (meshes_used.insert(node.mesh).second)
                scene.stats.primitives += meshes[node.mesh].size();
            // glTF ignores a skinned mesh node's own transform: its joints place it.
            const int skin = node.skin >= 0 && is_skinned(meshes[node.mesh]) ? node.skin : -1;
            const glm::mat4 placed = skin >= 0 ? glm::mat4(1) : world;
            std::optional<std::vector<glm::mat4>> instances =
                gltf::instance_transforms(ctx, item.node);
            if (!instances)
                placements.push_back({node.mesh, placed, item.node, skin, {}});
            else if (!instances->empty())
                placements.push_back({node.mesh, placed, item.node, skin, std::move(*instances)});
        }
        if (node.camera >= 0) {
            if (std::size_t(node.camera) >= model.cameras.size())
                ctx.fail("node " + std::to_string(item.node) + ": camera " +
                         std::to_string(node.camera) + " does not exist");
            scene.cameras.push_back(make_camera(ctx, node, world));
        }
        if (auto ext = node.extensions.find("KHR_lights_punctual");
            ext != node.extensions.end() && ext->second.Has("light"))
            scene.lights.push_back(make_light(ctx, ext->second.Get("light"), world));
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
            stack.push_back({*it, item.node, world});
    }
    scene.stats.meshes = meshes_used.size();
    scene.stats.instances = 0;
    for (const Placement& p : placements)
        scene.stats.instances += p.instanced() ? p.instances.size() : 1;
    // The node graph's shape does not change from pose to pose, so neither do the placements.
    if (flat.slots.empty()) size_geometry(ctx, placements, meshes, memory_budget, scene);
    describe_poses(model, placements, meshes, scene.stats);
    place_all(ctx, placements, meshes, flat, scene);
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

/// What AnimatedGltf keeps between poses.
struct AnimatedGltf::State {
    /// An animation writes its pose into the model (nodes, and through pointers materials,
    /// cameras and lights), so that everything the node graph places follows it. Each pose
    /// writes every property the played channels animate, so no rest pose needs restoring.
    tinygltf::Model model;
    std::vector<gltf::Animation> animations;
    /// Kept when an animation changes materials, which each pose then reads again.
    std::unique_ptr<gltf::TextureTable> textures;
    MeshCache meshes;
    Flattened flat;  ///< Where each placement's geometry is, and what posed it last.
    LoadOptions options;
    std::vector<int> roots;
};

AnimatedGltf::AnimatedGltf(const fs::path& file, const LoadOptions& options)
    : state_(std::make_unique<State>()) {
    State& st = *state_;
    st.options = options;
    scene_.source = file.string();
    st.model = gltf::read_model(file, scene_.warnings, &scene_.stats.extensions);
    const Context ctx = context();
    warn_unsupported_extensions(ctx);
    st.animations = gltf::read_animations(ctx);
    scene_.animations = gltf::describe_animations(st.animations);
    // Posed before the materials load, so that an animation that cannot be played fails
    // before the textures are decoded.
    if (options.anim_time)
        gltf::pose_nodes(ctx, st.animations, options.animation, *options.anim_time, st.model);
    scene_.variants = gltf::variant_names(ctx);
    gltf::apply_variant(ctx, scene_.variants, options.variant, st.model);
    gltf::check_attribute_types(ctx);
    if (gltf::animates_materials(st.animations))
        st.textures = std::make_unique<gltf::TextureTable>(ctx, scene_);
    gltf::load_materials(ctx, scene_, st.textures.get(), st.options.threads);
    st.roots = scene_roots(ctx, options.scene);
    place();
    if (!st.model.animations.empty() && !options.anim_time)
        ctx.warn(std::to_string(st.model.animations.size()) +
                 " animations not played (no animation time asked for): glint draws the nodes' "
                 "own transforms and weights");
    if (drawn_triangles(scene_) == 0) ctx.warn("the scene has no triangles to render");
}

AnimatedGltf::~AnimatedGltf() = default;

void AnimatedGltf::forget_poses() {
    state_.reset();
}

double AnimatedGltf::animation_duration() const {
    const State& st = *state_;
    std::vector<std::string> ignored;
    const Context ctx{st.model, scene_.source, ignored};
    return gltf::played_duration(ctx, st.animations, st.options.animation);
}

std::size_t AnimatedGltf::instances_placed() const {
    return state_->flat.placed;
}

gltf::Context AnimatedGltf::context() {
    return {state_->model, scene_.source, scene_.warnings};
}

void AnimatedGltf::pose(double time) {
    // A warning a pose repeats (such as weights that do not sum to 1) is given once.
    const std::size_t before = scene_.warnings.size();
    State& st = *state_;
    const Context ctx = context();
    gltf::pose_nodes(ctx, st.animations, st.options.animation, time, st.model);
    if (st.textures) gltf::load_materials(ctx, scene_, st.textures.get(), st.options.threads);
    place();
    auto& w = scene_.warnings;
    const auto seen = w.begin() + std::ptrdiff_t(before);
    w.erase(
        std::remove_if(seen, w.end(),
                       [&](const std::string& x) { return std::find(w.begin(), seen, x) != seen; }),
        w.end());
}

void AnimatedGltf::place() {
    State& st = *state_;
    const Context ctx = context();
    // The geometry arrays stay: a placement whose pose inputs did not change keeps its vertices.
    scene_.cameras.clear();
    scene_.lights.clear();
    SceneStats& stats = scene_.stats;
    stats.nodes = stats.meshes = stats.primitives = stats.instances = 0;
    stats.poses.clear();
    walk_nodes(ctx, st.roots, st.options.memory_budget, st.meshes, st.flat, scene_);
}

Scene load_gltf(const fs::path& file, const LoadOptions& options) {
    return AnimatedGltf(file, options).release();
}

}  // namespace glint
