#include "render/surface.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "render/sampling.h"

namespace glint {
namespace {

/// The interpolated vertex tangent, Gram-Schmidt-orthogonalised against the unit shading normal
/// n. When n was flipped onto the geometric side, the bitangent sign flips too, so that the
/// bitangent keeps its world direction. Falls back to Frame's tangent.
glm::vec4 shading_tangent(const Scene& scene, const glm::uvec3& t, const glm::vec3& b,
                          const glm::vec3& n, bool flipped) {
    // Hand-built scenes may leave the optional tangents out.
    if (scene.tangents.size() != scene.positions.size()) return glm::vec4(Frame(n).t, 1.0f);
    const glm::vec4& t0 = scene.tangents[t.x];
    const glm::vec4& t1 = scene.tangents[t.y];
    const glm::vec4& t2 = scene.tangents[t.z];
    glm::vec3 d = b.x * glm::vec3(t0) + b.y * glm::vec3(t1) + b.z * glm::vec3(t2);
    const float before = glm::length(d);
    d -= n * glm::dot(n, d);
    // What is left of a tangent (nearly) along the normal is rounding noise, not a direction.
    const float len = glm::length(d);
    // Corners of one triangle normally share a handedness; if not, the weighted majority wins.
    float w = b.x * t0.w + b.y * t1.w + b.z * t2.w < 0.0f ? -1.0f : 1.0f;
    if (flipped) w = -w;
    if (len > 1e-3f * before && std::isfinite(len)) return glm::vec4(d / len, w);
    return glm::vec4(Frame(n).t, 1.0f);
}

}  // namespace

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
    const bool flipped = glm::dot(ns, ng) < 0.0f;
    s.shading_normal = flipped ? -ns : ns;
    s.tangent = shading_tangent(scene, t, {b0, b1, b2}, s.shading_normal, flipped);
    s.texcoords[0] =
        b0 * scene.texcoords0[t.x] + b1 * scene.texcoords0[t.y] + b2 * scene.texcoords0[t.z];
    s.texcoords[1] =
        b0 * scene.texcoords1[t.x] + b1 * scene.texcoords1[t.y] + b2 * scene.texcoords1[t.z];
    s.uv_density = hit.prim < scene.triangle_uv_density.size() ? scene.triangle_uv_density[hit.prim]
                                                               : glm::vec2(0.0f);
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

glm::vec3 valid_reflection_normal(const glm::vec3& ng, const glm::vec3& ns, const glm::vec3& wo) {
    // With N = cos(phi) ng + sin(phi) x, x the unit part of ns across ng, the mirror direction's
    // height is 2 (wo.N)(N.ng) - wo.ng = a cos(2 phi) + b sin(2 phi), a = wo.ng, b = wo.x: a
    // cosine of 2 phi - atan2(b, a) with amplitude sqrt(a^2 + b^2). At phi = 0 (N = ng) it is
    // a, so where ns gives less than the threshold the crossing is the root past the peak.
    const float a = glm::dot(wo, ng);
    const float threshold = std::min(0.9f * a, 0.01f);
    const float ns_up = glm::dot(ns, ng);
    if (2.0f * glm::dot(wo, ns) * ns_up - a >= threshold) return ns;
    glm::vec3 x = ns - ns_up * ng;
    const float across = glm::length(x);
    if (!(across > 1e-6f)) return ng;
    x /= across;
    const float b = glm::dot(wo, x);
    const float amplitude = std::sqrt(a * a + b * b);
    const float phi =
        0.5f * (std::atan2(b, a) + std::acos(std::clamp(threshold / amplitude, -1.0f, 1.0f)));
    const float phi_ns = std::atan2(across, ns_up);
    const float p = std::clamp(phi, 0.0f, phi_ns);
    return glm::normalize(std::cos(p) * ng + std::sin(p) * x);
}

FacingNormals facing_normals(const SurfacePoint& s, const glm::vec3& shading, const Ray& ray) {
    const glm::vec3 ng = s.front_face ? s.geometric_normal : -s.geometric_normal;
    const glm::vec3 ns = s.front_face ? shading : -shading;
    return {ng, valid_reflection_normal(ng, ns, -glm::normalize(ray.dir))};
}

}  // namespace glint
