#include "render/surface.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "geometry/transform.h"
#include "render/sampling.h"

namespace glint {
namespace {

/// The corners of a hit on the scene's own triangles: its vertex arrays, read in place.
struct OwnCorners {
    OwnCorners(const Scene& scene, const Hit& hit)
        : g(scene),
          t(scene.triangles[hit.prim]),
          b{1.0f - hit.u - hit.v, hit.u, hit.v},
          prim(hit.prim) {}

    const glm::vec3& p(int k) const { return g.positions[t[k]]; }
    const glm::vec3& n(int k) const { return g.normals[t[k]]; }
    /// Hand-built scenes may leave the optional tangents out.
    bool has_tangents() const { return g.tangents.size() == g.positions.size(); }
    const glm::vec4& tangent(int k) const { return g.tangents[t[k]]; }
    const glm::vec2& uv0(int k) const { return g.texcoords0[t[k]]; }
    const glm::vec2& uv1(int k) const { return g.texcoords1[t[k]]; }
    const glm::vec4& color(int k) const { return g.colors[t[k]]; }
    uint32_t material() const { return g.triangle_materials[prim]; }
    glm::vec2 uv_density() const {
        return prim < g.triangle_uv_density.size() ? g.triangle_uv_density[prim] : glm::vec2(0.0f);
    }
    /// The vertices are exact: the position's error is that of interpolating them alone.
    glm::vec3 position_error(const glm::vec3& interpolation) const { return interpolation; }

    const Geometry& g;
    const glm::uvec3 t;
    const float b[3];  ///< The hit's barycentrics of these corners.
    const uint32_t prim;
};

/// The corners of a hit on an instance: its mesh's vertices moved by the instance's map as
/// flattened() moves them, corners 1 and 2 (and their barycentrics) swapped when the map
/// mirrors, so that they wind counter-clockwise around the front.
struct InstanceCorners {
    InstanceCorners(const Scene& scene, const Hit& hit) {
        const Instance& instance = scene.instances[hit.instance];
        const Geometry& mesh = scene.instanced_meshes[instance.mesh];
        const VertexTransform map(instance.to_world);
        const glm::vec3 translation(instance.to_world[3]);
        const glm::mat3 abs_linear(glm::abs(map.linear[0]), glm::abs(map.linear[1]),
                                   glm::abs(map.linear[2]));
        // The map's inverse, the transpose of the normals' matrix, moves rays into the mesh.
        const glm::mat3 abs_inverse = glm::transpose(glm::mat3(
            glm::abs(map.normals[0]), glm::abs(map.normals[1]), glm::abs(map.normals[2])));
        const glm::vec3 abs_inverse_translation =
            glm::abs(glm::transpose(map.normals) * translation);
        const glm::uvec3 t = map.winding(mesh.triangles[hit.prim]);
        const glm::vec3 bary = map.winding(glm::vec3(1.0f - hit.u - hit.v, hit.u, hit.v));
        has_tangents_ = mesh.tangents.size() == mesh.positions.size();
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = t[k];
            const glm::vec3& local = mesh.positions[v];
            p_[k] = map.point(local);
            // Moving a corner out (4 operations a component), and a ray's origin back in,
            // which must not land it on the far side of the surface: both bounded, the second
            // mapped back to world units.
            const glm::vec3 out =
                gamma_bound(4) * (abs_linear * glm::abs(local) + glm::abs(translation));
            const glm::vec3 in =
                gamma_bound(4) * (abs_inverse * glm::abs(p_[k]) + abs_inverse_translation);
            p_error_[k] = out + abs_linear * in;
            n_[k] = map.normal(mesh.normals[v]);
            tangent_[k] = has_tangents_ ? map.tangent(mesh.tangents[v]) : glm::vec4(0.0f);
            uv0_[k] = mesh.texcoords0[v];
            uv1_[k] = mesh.texcoords1[v];
            color_[k] = mesh.colors[v];
            b[k] = bary[k];
        }
        material_ = mesh.triangle_materials[hit.prim];
        const Triangle world{p_[0], p_[1], p_[2]};
        uv_density_ = {glint::uv_density(world, uv0_[0], uv0_[1], uv0_[2]),
                       glint::uv_density(world, uv1_[0], uv1_[1], uv1_[2])};
    }

    const glm::vec3& p(int k) const { return p_[k]; }
    const glm::vec3& n(int k) const { return n_[k]; }
    bool has_tangents() const { return has_tangents_; }
    const glm::vec4& tangent(int k) const { return tangent_[k]; }
    const glm::vec2& uv0(int k) const { return uv0_[k]; }
    const glm::vec2& uv1(int k) const { return uv1_[k]; }
    const glm::vec4& color(int k) const { return color_[k]; }
    uint32_t material() const { return material_; }
    glm::vec2 uv_density() const { return uv_density_; }
    glm::vec3 position_error(const glm::vec3& interpolation) const {
        return interpolation + b[0] * p_error_[0] + b[1] * p_error_[1] + b[2] * p_error_[2];
    }

    float b[3];

  private:
    glm::vec3 p_[3], p_error_[3], n_[3];
    glm::vec4 tangent_[3];
    glm::vec2 uv0_[3], uv1_[3];
    glm::vec4 color_[3];
    bool has_tangents_;
    uint32_t material_;
    glm::vec2 uv_density_;
};

/// b0 v(0) + b1 v(1) + b2 v(2).
template <class C, class Attribute>
auto interpolate(const C& c, Attribute v) {
    return c.b[0] * v(0) + c.b[1] * v(1) + c.b[2] * v(2);
}

/// The interpolated vertex tangent, Gram-Schmidt-orthogonalised against the unit shading normal
/// n. When n was flipped onto the geometric side, the bitangent sign flips too, so that the
/// bitangent keeps its world direction. Falls back to Frame's tangent.
template <class C>
glm::vec4 shading_tangent(const C& c, const glm::vec3& n, bool flipped) {
    if (!c.has_tangents()) return glm::vec4(Frame(n).t, 1.0f);
    glm::vec3 d = interpolate(c, [&](int k) { return glm::vec3(c.tangent(k)); });
    const float before = glm::length(d);
    d -= n * glm::dot(n, d);
    // What is left of a tangent (nearly) along the normal is rounding noise, not a direction.
    const float len = glm::length(d);
    // Corners of one triangle normally share a handedness; if not, the weighted majority wins.
    float w = interpolate(c, [&](int k) { return c.tangent(k).w; }) < 0.0f ? -1.0f : 1.0f;
    if (flipped) w = -w;
    if (len > 1e-3f * before && std::isfinite(len)) return glm::vec4(d / len, w);
    return glm::vec4(Frame(n).t, 1.0f);
}

template <class C>
SurfacePoint surface_from(const C& c, const Ray& ray) {
    const float b0 = c.b[0], b1 = c.b[1], b2 = c.b[2];
    const glm::vec3 &p0 = c.p(0), &p1 = c.p(1), &p2 = c.p(2);
    SurfacePoint s;
    // Interpolating the corners is more accurate than origin + t * dir, and has a known bound.
    s.position = b0 * p0 + b1 * p1 + b2 * p2;
    s.position_error = c.position_error(barycentric_error(p0, p1, p2, b0, b1, b2));
    glm::vec3 ng = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(ng);
    ng = len > 0.0f ? ng / len : -ray.dir;
    s.geometric_normal = ng;
    glm::vec3 ns = interpolate(c, [&](int k) { return c.n(k); });
    const float ns_len = glm::length(ns);
    ns = ns_len > 1e-20f && std::isfinite(ns_len) ? ns / ns_len : ng;
    // Keep the shading normal in the geometric normal's hemisphere (files with inverted vertex
    // normals would otherwise shade inside out).
    const bool flipped = glm::dot(ns, ng) < 0.0f;
    s.shading_normal = flipped ? -ns : ns;
    s.tangent = shading_tangent(c, s.shading_normal, flipped);
    s.texcoords[0] = interpolate(c, [&](int k) { return c.uv0(k); });
    s.texcoords[1] = interpolate(c, [&](int k) { return c.uv1(k); });
    s.uv_density = c.uv_density();
    s.color = interpolate(c, [&](int k) { return c.color(k); });
    s.material = c.material();
    s.front_face = glm::dot(ray.dir, ng) < 0.0f;
    // Lift the point above every corner's tangent plane it lies below, weighted by barycentrics.
    // Only on the front: the vertex normals describe the front side's curvature.
    s.shading_position = s.position;
    if (s.front_face) {
        for (int i = 0; i < 3; ++i) {
            const glm::vec3& n = c.n(i);
            const float below = std::min(0.0f, glm::dot(s.position - c.p(i), n));
            s.shading_position -= c.b[i] * below * n;
        }
    }
    return s;
}

/// Out of line, so that the instance's large frame of moved corners does not weigh on every
/// other hit's call.
[[gnu::noinline]] SurfacePoint instance_surface(const Scene& scene, const Ray& ray,
                                                const Hit& hit) {
    return surface_from(InstanceCorners(scene, hit), ray);
}

}  // namespace

const Geometry& hit_geometry(const Scene& scene, const Hit& hit) {
    return hit.instance == no_instance ? scene
                                       : scene.instanced_meshes[scene.instances[hit.instance].mesh];
}

uint32_t hit_material(const Scene& scene, const Hit& hit) {
    return hit_geometry(scene, hit).triangle_materials[hit.prim];
}

Triangle hit_triangle(const Scene& scene, const Hit& hit) {
    if (hit.instance == no_instance) return scene.triangle(hit.prim);
    const Instance& instance = scene.instances[hit.instance];
    return VertexTransform(instance.to_world)
        .triangle(scene.instanced_meshes[instance.mesh].triangle(hit.prim));
}

SurfacePoint surface_at(const Scene& scene, const Ray& ray, const Hit& hit) {
    if (hit.instance != no_instance) return instance_surface(scene, ray, hit);
    return surface_from(OwnCorners(scene, hit), ray);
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
