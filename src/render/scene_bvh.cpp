#include "render/scene_bvh.h"

namespace glint {

const Accelerator& SceneBvh::update(const Scene& scene) {
    const WideBvh& world = world_.update(geometry_triangles(scene));
    if (scene.instances.empty()) return world;
    instanced_.reset();
    if (meshes_.size() != scene.instanced_meshes.size())
        meshes_.assign(scene.instanced_meshes.size(), SequenceBvh(options_, mode_));
    std::vector<const Accelerator*> meshes;
    std::vector<Aabb> bounds;
    for (std::size_t m = 0; m < meshes_.size(); ++m) {
        const std::vector<Triangle> triangles = geometry_triangles(scene.instanced_meshes[m]);
        meshes.push_back(&meshes_[m].update(triangles));
        Aabb box;
        for (const Triangle& t : triangles)
            if (is_finite(t)) box.extend(bounds_of(t));
        bounds.push_back(box);
    }
    instanced_.emplace(scene.triangles.empty() ? nullptr : &world, std::move(meshes), bounds,
                       scene.instances, options_);
    return *instanced_;
}

int SceneBvh::builds() const {
    int n = world_.builds();
    for (const SequenceBvh& m : meshes_) n += m.builds();
    return n;
}

int SceneBvh::refits() const {
    int n = world_.refits();
    for (const SequenceBvh& m : meshes_) n += m.refits();
    return n;
}

std::size_t estimated_accelerator_bytes(const Scene& scene, float split_budget) {
    std::size_t triangles = scene.triangles.size();
    for (const Geometry& mesh : scene.instanced_meshes) triangles += mesh.triangles.size();
    return WideBvh::estimated_build_bytes(triangles, split_budget) + triangles * sizeof(Triangle) +
           scene.instances.size() * (InstancedBvh::bytes_per_instance + sizeof(Aabb));
}

}  // namespace glint
