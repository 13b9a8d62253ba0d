#include "render/scene_bvh.h"

#include <algorithm>
#include <numeric>

namespace glint {

std::vector<uint32_t> volumes_last(const Geometry& geometry,
                                   const std::vector<Material>& materials) {
    const std::size_t n = geometry.triangles.size();
    if (geometry.triangle_materials.size() != n) return {};
    auto volume = [&](uint32_t i) {
        const Material& m = materials[geometry.triangle_materials[i]];
        return !m.thin_walled() &&
               (m.transmission_factor > 0.0f || m.diffuse_transmission_factor > 0.0f);
    };
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_partition(order.begin(), order.end(), [&](uint32_t i) { return !volume(i); });
    if (std::is_sorted(order.begin(), order.end())) return {};
    return order;
}

const Accelerator& SceneBvh::update(Part& part, const Geometry& geometry,
                                    const std::vector<Material>& materials) {
    std::vector<uint32_t> order = volumes_last(geometry, materials);
    if (order != part.order) {
        // A refit keeps the triangles' order: a new order (a material animated into or out of
        // being a volume) needs a new tree.
        part.retired_builds += part.bvh.builds();
        part.retired_refits += part.bvh.refits();
        part.bvh = SequenceBvh(options_, mode_);
        part.order = std::move(order);
        part.positions.assign(part.order.size(), 0);
        for (std::size_t k = 0; k < part.order.size(); ++k)
            part.positions[part.order[k]] = uint32_t(k);
    }
    part.view.reset();
    if (part.order.empty()) return part.bvh.update(geometry_triangles(geometry));
    std::vector<Triangle> ordered(part.order.size());
    for (std::size_t k = 0; k < ordered.size(); ++k) ordered[k] = geometry.triangle(part.order[k]);
    return part.view.emplace(part.bvh.update(ordered), part.order, part.positions);
}

const Accelerator& SceneBvh::update(const Scene& scene) {
    const Accelerator& world = update(world_, scene, scene.materials);
    if (scene.instances.empty()) return world;
    instanced_.reset();
    if (meshes_.size() != scene.instanced_meshes.size()) {
        meshes_.clear();
        for (std::size_t m = 0; m < scene.instanced_meshes.size(); ++m)
            meshes_.push_back(Part{SequenceBvh(options_, mode_), {}, {}, {}});
    }
    std::vector<const Accelerator*> meshes;
    std::vector<Aabb> bounds;
    for (std::size_t m = 0; m < meshes_.size(); ++m) {
        const Geometry& mesh = scene.instanced_meshes[m];
        meshes.push_back(&update(meshes_[m], mesh, scene.materials));
        Aabb box;
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
            if (const Triangle t = mesh.triangle(i); is_finite(t)) box.extend(bounds_of(t));
        bounds.push_back(box);
    }
    instanced_.emplace(scene.triangles.empty() ? nullptr : &world, std::move(meshes), bounds,
                       scene.instances, options_);
    return *instanced_;
}

int SceneBvh::builds() const {
    int n = world_.bvh.builds() + world_.retired_builds;
    for (const Part& m : meshes_) n += m.bvh.builds() + m.retired_builds;
    return n;
}

int SceneBvh::refits() const {
    int n = world_.bvh.refits() + world_.retired_refits;
    for (const Part& m : meshes_) n += m.bvh.refits() + m.retired_refits;
    return n;
}

std::size_t estimated_accelerator_bytes(const Scene& scene, float split_budget) {
    std::size_t triangles = scene.triangles.size();
    for (const Geometry& mesh : scene.instanced_meshes) triangles += mesh.triangles.size();
    return WideBvh::estimated_build_bytes(triangles, split_budget) + triangles * sizeof(Triangle) +
           scene.instances.size() * (InstancedBvh::bytes_per_instance + sizeof(Aabb));
}

}  // namespace glint
