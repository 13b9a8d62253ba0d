#include "scene/scene.h"

#include "geometry/transform.h"
#include "scene/texture.h"

namespace glint {

std::vector<Triangle> geometry_triangles(const Geometry& geometry) {
    std::vector<Triangle> out(geometry.triangles.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = geometry.triangle(i);
    return out;
}

glm::vec2 Geometry::uv_densities(std::size_t i) const {
    const glm::uvec3& t = triangles[i];
    const Triangle corners = triangle(i);
    return {uv_density(corners, texcoords0[t.x], texcoords0[t.y], texcoords0[t.z]),
            uv_density(corners, texcoords1[t.x], texcoords1[t.y], texcoords1[t.z])};
}

std::size_t drawn_triangles(const Scene& scene) {
    std::size_t n = scene.triangles.size();
    for (const Instance& instance : scene.instances)
        n += scene.instanced_meshes[instance.mesh].triangles.size();
    return n;
}

namespace {

/// Appends `mesh`, moved to the world by `to_world`, to the scene's own geometry.
void append_placed(Geometry& world, const Geometry& mesh, const glm::mat4& to_world) {
    const VertexTransform map(to_world);
    const uint32_t base = uint32_t(world.positions.size());
    const std::size_t n = mesh.positions.size();
    auto attribute = [&](const auto& from, auto& to, auto value, auto fallback) {
        for (std::size_t i = 0; i < n; ++i)
            to.push_back(i < from.size() ? value(from[i]) : fallback);
    };
    auto same = [](const auto& x) { return x; };
    attribute(
        mesh.positions, world.positions, [&](glm::vec3 p) { return map.point(p); },
        glm::vec3(0.0f));
    attribute(
        mesh.normals, world.normals, [&](glm::vec3 v) { return map.normal(v); }, glm::vec3(0.0f));
    // Tangents are optional in hand-built scenes: kept when either side has them.
    if (!mesh.tangents.empty()) world.tangents.resize(base, glm::vec4(0, 0, 0, 1));
    if (!world.tangents.empty())
        attribute(
            mesh.tangents, world.tangents, [&](glm::vec4 t) { return map.tangent(t); },
            glm::vec4(0, 0, 0, 1));
    attribute(mesh.texcoords0, world.texcoords0, same, glm::vec2(0.0f));
    attribute(mesh.texcoords1, world.texcoords1, same, glm::vec2(0.0f));
    attribute(mesh.colors, world.colors, same, glm::vec4(1.0f));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = map.winding(mesh.triangles[i] + base);
        world.triangles.push_back(t);
        world.triangle_materials.push_back(mesh.triangle_materials[i]);
        world.triangle_uv_density.push_back(world.uv_densities(world.triangles.size() - 1));
    }
}

}  // namespace

Scene flattened(Scene scene) {
    // Hand-built scenes may leave the per-triangle densities out; appended triangles add theirs.
    scene.triangle_uv_density.resize(scene.triangles.size(), glm::vec2(0.0f));
    for (const Instance& instance : scene.instances)
        append_placed(scene, scene.instanced_meshes[instance.mesh], instance.to_world);
    scene.instances.clear();
    scene.instanced_meshes.clear();
    return scene;
}

}  // namespace glint
