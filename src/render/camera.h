#pragma once

#include <glm/vec2.hpp>
#include <string>

#include "geometry/aabb.h"
#include "geometry/ray.h"
#include "scene/scene.h"

namespace glint {

/// Makes primary rays for one camera and one output size. Conventions: film position (0, 0)
/// is the top-left corner of the image and (width, height) the bottom-right, so pixel (x, y)'s
/// centre is (x + 0.5, y + 0.5); the camera looks down its local -Z with +Y up; ray directions
/// are unit length, so t is distance (for orthographic cameras, from the camera plane).
/// A ray's footprint as a cone (Akenine-Moller et al. 2019): its width at the origin and how
/// fast it widens, in radians. Texture lookups use width_at(t) to pick a mip level.
struct RayCone {
    float width = 0.0f;
    float spread = 0.0f;
    float width_at(float t) const { return width + spread * t; }
};

class Camera {
  public:
    Camera(const CameraSpec& spec, int width, int height);

    /// The ray through a film position, in pixels.
    Ray generate_ray(glm::vec2 film) const;
    /// The footprint of one pixel's rays: widening by a pixel's angle (perspective) or a pixel
    /// wide from the start (orthographic).
    RayCone pixel_cone() const;

  private:
    Projection projection_;
    glm::vec3 origin_, right_, up_, forward_;
    glm::vec2
        half_extent_;  ///< Perspective: tangents of the half angles; orthographic: xmag, ymag.
    glm::vec2 inv_size_;
};

/// Picks a scene camera: by index in depth-first order ("0", "1", ...) or by node name.
/// Throws Error naming the scene when there is no such camera.
const CameraSpec& select_camera(const Scene& scene, const std::string& selector);

/// The output size when none is asked for: 1280 x 720, or 720 high with the camera's own aspect
/// ratio (perspective aspectRatio, or xmag / ymag for orthographic cameras).
glm::ivec2 default_resolution(const CameraSpec* camera);

}  // namespace glint
