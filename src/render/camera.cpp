#include "render/camera.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/geometric.hpp>

#include "base/error.h"

namespace glint {

Camera::Camera(const CameraSpec& spec, int width, int height)
    : projection_(spec.projection),
      origin_(spec.to_world[3]),
      right_(glm::normalize(glm::vec3(spec.to_world[0]))),
      up_(glm::normalize(glm::vec3(spec.to_world[1]))),
      forward_(-glm::normalize(glm::vec3(spec.to_world[2]))),
      inv_size_(1.0f / float(width), 1.0f / float(height)) {
    if (projection_ == Projection::perspective) {
        // yfov is vertical; the horizontal extent follows from the output's aspect ratio.
        const float tan_y = std::tan(0.5f * spec.yfov);
        half_extent_ = {tan_y * float(width) / float(height), tan_y};
    } else {
        half_extent_ = {spec.xmag, spec.ymag};
    }
}

Ray Camera::generate_ray(glm::vec2 film) const {
    // Screen coordinates in [-1, 1], +y up (film rows grow downwards).
    const float sx = 2.0f * film.x * inv_size_.x - 1.0f;
    const float sy = 1.0f - 2.0f * film.y * inv_size_.y;
    Ray ray;
    if (projection_ == Projection::perspective) {
        ray.origin = origin_;
        ray.dir =
            glm::normalize(sx * half_extent_.x * right_ + sy * half_extent_.y * up_ + forward_);
    } else {
        ray.origin = origin_ + sx * half_extent_.x * right_ + sy * half_extent_.y * up_;
        ray.dir = forward_;
    }
    return ray;
}

RayCone Camera::pixel_cone() const {
    const float pixel = 2.0f * half_extent_.y * inv_size_.y;
    return projection_ == Projection::perspective ? RayCone{0.0f, pixel} : RayCone{pixel, 0.0f};
}

const CameraSpec& select_camera(const Scene& scene, const std::string& selector) {
    int index = -1;
    const char* end = selector.data() + selector.size();
    if (auto [ptr, ec] = std::from_chars(selector.data(), end, index);
        ec == std::errc() && ptr == end) {
        if (index < 0 || std::size_t(index) >= scene.cameras.size())
            throw Error(scene.source + ": camera " + selector + " does not exist (the scene has " +
                        std::to_string(scene.cameras.size()) + ")");
        return scene.cameras[index];
    }
    for (const CameraSpec& c : scene.cameras)
        if (c.name == selector) return c;
    std::string known;
    for (std::size_t i = 0; i < scene.cameras.size(); ++i)
        known += (i ? ", camera " : "camera ") + std::to_string(i) +
                 (scene.cameras[i].name.empty() ? "" : " '" + scene.cameras[i].name + "'");
    throw Error(scene.source + ": no camera named '" + selector + "' (" +
                (known.empty() ? "the file has no cameras" : "the file has " + known) + ")");
}

glm::ivec2 default_resolution(const CameraSpec* camera) {
    float aspect = 0.0f;
    if (camera && camera->projection == Projection::perspective) aspect = camera->aspect_ratio;
    if (camera && camera->projection == Projection::orthographic)
        aspect = std::abs(camera->xmag / camera->ymag);
    if (!(aspect > 0.0f) || !std::isfinite(aspect)) return {1280, 720};
    return {std::clamp(int(std::lround(720.0f * aspect)), 1, 16384), 720};
}

}  // namespace glint
