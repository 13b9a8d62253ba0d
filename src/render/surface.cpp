#include "render/surface.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"

namespace glint {

SurfacePoint surface_at(const Scene& scene, const Ray& ray, const Hit& hit) {
    const glm::uvec3 t = scene.triangles[hit.prim];
    const float b1 = hit.u, b2 = hit.v, b0 = 1.0f - b1 - b2;
    const glm::vec3 &p0 = scene.positions[t.x], &p1 = scene.positions[t.y],
                    &p2 = scene.positions[t.z];
    SurfacePoint s;
    // Interpolating the corners is more accurate than origin + t * dir, and has a known bound.
    s.position = b0 * p0 + b1 * p1 + b2 * p2;
    s.position_error = barycentric_error(p0, p1, p2, b0, b1, b2);
    glm::vec3 ng = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(ng);
    ng = len > 0.0f ? ng / len : -ray.dir;
    s.geometric_normal = ng;
    glm::vec3 ns = b0 * scene.normals[t.x] + b1 * scene.normals[t.y] + b2 * scene.normals[t.z];
    const float ns_len = glm::length(ns);
    ns = ns_len > 1e-20f && std::isfinite(ns_len) ? ns / ns_len : ng;
    // Keep the shading normal in the geometric normal's hemisphere (files with inverted vertex
    // normals would otherwise shade inside out).
    s.shading_normal = glm::dot(ns, ng) < 0.0f ? -ns : ns;
    s.texcoords[0] =
        b0 * scene.texcoords0[t.x] + b1 * scene.texcoords0[t.y] + b2 * scene.texcoords0[t.z];
    s.texcoords[1] =
        b0 * scene.texcoords1[t.x] + b1 * scene.texcoords1[t.y] + b2 * scene.texcoords1[t.z];
    s.color = b0 * scene.colors[t.x] + b1 * scene.colors[t.y] + b2 * scene.colors[t.z];
    s.material = scene.triangle_materials[hit.prim];
    s.front_face = glm::dot(ray.dir, ng) < 0.0f;
    // Lift the point above every corner's tangent plane it lies below, weighted by barycentrics.
    // Only on the front: the vertex normals describe the front side's curvature.
    s.shading_position = s.position;
    if (s.front_face) {
        const glm::vec3* corners[3] = {&p0, &p1, &p2};
        const float weights[3] = {b0, b1, b2};
        const uint32_t ids[3] = {t.x, t.y, t.z};
        for (int i = 0; i < 3; ++i) {
            const glm::vec3& n = scene.normals[ids[i]];
            const float below = std::min(0.0f, glm::dot(s.position - *corners[i], n));
            s.shading_position -= weights[i] * below * n;
        }
    }
    return s;
}

}  // namespace glint
