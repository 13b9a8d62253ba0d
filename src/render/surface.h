#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "accel/accelerator.h"
#include "scene/scene.h"

namespace glint {

/// Everything shading needs to know about a ray's hit point.
struct SurfacePoint {
    glm::vec3 position;
    glm::vec3 position_error;  ///< Per-component bound on the rounding error of position.
    /// Where rays towards lights start from: position lifted onto the vertices' tangent planes
    /// (Hanika 2021, "Hacking the shadow terminator"), so that coarse smooth-shaded meshes do not
    /// shadow their own lit side in facet-shaped steps. Equal to position on flat triangles.
    glm::vec3 shading_position;
    glm::vec3 geometric_normal;  ///< Unit; the side the corners wind counter-clockwise around.
    glm::vec3 shading_normal;    ///< Unit; interpolated vertex normal, on the geometric side.
    /// xyz: unit tangent, orthogonal to shading_normal; w = +-1: the normal map's bitangent is
    /// cross(shading_normal, xyz) * w. Interpolated from the vertex tangents, or any tangent
    /// when those are missing or degenerate.
    glm::vec4 tangent;
    glm::vec2 texcoords[2];
    glm::vec2 uv_density;  ///< The triangle's UV units per world unit, per UV set (texture LOD).
    glm::vec4 color;       ///< Interpolated COLOR_0.
    uint32_t material;
    bool front_face;  ///< The ray arrived from the geometric normal's side.
};

/// The shading normal ns (unit, on ng's side) turned towards ng just enough that the mirror
/// direction of wo about it stays above the geometric surface (ng . r at least
/// min(0.9 ng . wo, 0.01)), keeping its azimuth; ns itself where it already does. A normal map
/// or interpolated normal tilted away from a grazing viewer would otherwise send the centre of
/// every glossy lobe below the surface, where no light can leave (a dark rim, a dark groove).
/// wo is unit and on ng's side.
glm::vec3 valid_reflection_normal(const glm::vec3& ng, const glm::vec3& ns, const glm::vec3& wo);

/// The normals to shade a hit with, both turned to the side the ray came from: the geometric
/// one, and `shading` (interpolated or normal-mapped, given on the geometric normal's side)
/// made valid for the viewer by valid_reflection_normal().
struct FacingNormals {
    glm::vec3 geometric, shading;
};
FacingNormals facing_normals(const SurfacePoint& s, const glm::vec3& shading, const Ray& ray);

/// Interpolates the hit's attributes, in world space (an instance's moved by its map).
/// Degenerate vertex normals fall back to the face normal.
SurfacePoint surface_at(const Scene& scene, const Ray& ray, const Hit& hit);

/// The geometry the hit's triangle index refers to: the scene's own, or the instance's mesh.
const Geometry& hit_geometry(const Scene& scene, const Hit& hit);
/// The material of the hit triangle.
uint32_t hit_material(const Scene& scene, const Hit& hit);
/// The hit triangle's corners in world space, counter-clockwise around its front.
Triangle hit_triangle(const Scene& scene, const Hit& hit);

}  // namespace glint
