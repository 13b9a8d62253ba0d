#include "accel/instanced_bvh.h"

#include <cmath>
#include <glm/matrix.hpp>
#include <limits>
#include <set>

#include "accel/binary_traversal.h"
#include "geometry/transform.h"

namespace glint {

InstancedBvh::InstancedBvh(const Accelerator* world, std::vector<const Accelerator*> meshes,
                           std::span<const Aabb> bounds, std::span<const Instance> instances,
                           const BvhOptions& options)
    : world_(world), meshes_(std::move(meshes)) {
    std::vector<Aabb> boxes(instances.size());
    for (std::size_t i = 0; i < instances.size(); ++i)
        boxes[i] = transform_box(instances[i].to_world, bounds[instances[i].mesh]);
    // One instance per leaf: its test is a whole traversal of the mesh's tree.
    BvhOptions top = options;
    top.max_leaf_size = 1;
    top.split_budget = 0.0f;
    BvhTree tree = build_bvh_tree(boxes, top);
    nodes_ = std::move(tree.nodes);
    instance_ids_ = std::move(tree.prim_ids);
    mesh_of_.reserve(instance_ids_.size());
    from_world_.reserve(instance_ids_.size());
    for (uint32_t id : instance_ids_) {
        mesh_of_.push_back(instances[id].mesh);
        // Inverted in double: the float inverse of a large translation loses digits the ray
        // needs.
        from_world_.push_back(glm::mat4(glm::inverse(glm::dmat4(instances[id].to_world))));
    }
}

template <bool any_hit>
std::optional<Hit> InstancedBvh::traverse(const Ray& ray_in) const {
    Ray ray = ray_in;
    std::optional<Hit> best;
    if constexpr (any_hit) {
        if (world_ && world_->occluded(within(ray, no_instance)))
            return Hit{ray.t_max, 0.0f, 0.0f, 0, no_instance};
    } else if (world_) {
        best = world_->intersect(within(ray, no_instance));
    }
    const glm::vec3 sum = ray.origin + ray.dir;  // NaN or inf in any component shows up here.
    if (nodes_.empty() || !std::isfinite(sum.x + sum.y + sum.z) || !(ray.t_min <= ray.t_max))
        return best;
    if (best) ray.t_max = best->t;
    const glm::vec3 inv_dir = inverse_direction(ray.dir);
    auto entry = [&](const Aabb& box) {
        return slab_entry(box, ray.origin, inv_dir, ray.t_min, ray.t_max);
    };
    walk_binary_bvh(nodes_, ray.t_max, entry, [&](const BvhNode& node) {
        const uint32_t k = node.first;  // One instance per leaf.
        const glm::mat4& m = from_world_[k];
        Ray local = within(ray, instance_ids_[k]);
        local.origin = glm::vec3(m * glm::vec4(ray.origin, 1.0f));
        local.dir = glm::mat3(m) * ray.dir;
        const Accelerator& mesh = *meshes_[mesh_of_[k]];
        if constexpr (any_hit) {
            if (!mesh.occluded(local)) return false;
            best = Hit{ray.t_max, 0.0f, 0.0f, 0, instance_ids_[k]};
            return true;
        } else {
            std::optional<Hit> h = mesh.intersect(local);
            if (!h) return false;
            h->instance = instance_ids_[k];
            if (replaces(best, *h)) {
                best = h;
                ray.t_max = h->t;
            }
            return false;
        }
    });
    return best;
}

std::optional<Hit> InstancedBvh::intersect(const Ray& ray) const {
    return traverse<false>(ray);
}

bool InstancedBvh::occluded(const Ray& ray) const {
    return traverse<true>(ray).has_value();
}

std::size_t InstancedBvh::memory_bytes() const {
    std::size_t bytes =
        nodes_.capacity() * sizeof(BvhNode) + instance_ids_.capacity() * sizeof(uint32_t) +
        mesh_of_.capacity() * sizeof(uint32_t) + from_world_.capacity() * sizeof(glm::mat4);
    const std::set<const Accelerator*> traced(meshes_.begin(), meshes_.end());
    for (const Accelerator* a : traced) bytes += a ? a->memory_bytes() : 0;
    return bytes + (world_ ? world_->memory_bytes() : 0);
}

}  // namespace glint
