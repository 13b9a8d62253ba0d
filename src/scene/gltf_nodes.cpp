#include "scene/gltf_nodes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace glint::gltf {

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

std::vector<glm::mat4> world_transforms(const Context& ctx) {
    const auto& nodes = ctx.model.nodes;
    constexpr int none = -1;
    std::vector<int> parent(nodes.size(), none);
    for (std::size_t i = 0; i < nodes.size(); ++i)
        for (int c : nodes[i].children) {
            if (c < 0 || std::size_t(c) >= nodes.size())
                ctx.fail("node " + std::to_string(i) + ": child node " + std::to_string(c) +
                         " does not exist");
            // A second parent is refused where the scene is walked; the first one counts here.
            if (parent[c] == none) parent[c] = int(i);
        }
    std::vector<glm::mat4> world(nodes.size());
    std::vector<bool> done(nodes.size(), false);
    std::vector<int> chain;
    for (std::size_t start = 0; start < nodes.size(); ++start) {
        // Climb to the first node whose world transform is known (or a root), then come back
        // down; a chain longer than the node count has gone round a cycle.
        chain.clear();
        for (int n = int(start); n != none && !done[n]; n = parent[n]) {
            if (chain.size() > nodes.size())
                ctx.fail("node " + std::to_string(start) +
                         " is its own ancestor (the node graph has a cycle)");
            chain.push_back(n);
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const int p = parent[*it];
            world[*it] = (p == none ? glm::mat4(1) : world[p]) * local_transform(nodes[*it]);
            done[*it] = true;
        }
    }
    return world;
}

}  // namespace glint::gltf
