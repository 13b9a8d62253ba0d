#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/surface.h"
#include "scene/scene.h"

namespace glint {

/// Base colour and alpha: factor x texture x vertex colour (glTF 3.9.2), linear.
glm::vec4 base_color(const Scene& scene, const SurfacePoint& s);

/// Emitted radiance towards the viewer: emissiveFactor x emissiveTexture x strength, from the
/// front face only unless the material is double-sided.
glm::vec3 emission(const Scene& scene, const SurfacePoint& s);

/// Whether the hit is cut away by alphaMode MASK (alpha below the cutoff).
bool alpha_masked(const Scene& scene, const SurfacePoint& s);

}  // namespace glint
