#include "render/framing.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <vector>

namespace glint {
namespace {

/// The vertical axis turntables orbit: through the centre of the scene's bounds.
glm::vec3 pivot_of(const Scene& scene) {
    return scene.bounds.empty() ? glm::vec3(0.0f) : scene.bounds.centre();
}

/// Calls visit(p) for every vertex of every triangle, as seen with the scene turned by each of
/// `turns` about the pivot's vertical axis (once, unturned, when there are none).
template <class Visit>
void for_each_vertex(const Scene& scene, std::span<const float> turns, Visit visit) {
    const glm::vec3 pivot = pivot_of(scene);
    std::vector<glm::mat3> rotations;
    for (float a : turns)
        rotations.push_back(glm::mat3(glm::rotate(glm::mat4(1.0f), -a, glm::vec3(0, 1, 0))));
    if (rotations.empty()) rotations.push_back(glm::mat3(1.0f));
    // Each vertex once, however many triangles share it.
    std::vector<bool> used(scene.positions.size(), false);
    for (const auto& t : scene.triangles) used[t.x] = used[t.y] = used[t.z] = true;
    for (std::size_t i = 0; i < used.size(); ++i)
        if (used[i])
            for (const glm::mat3& r : rotations) visit(pivot + r * (scene.positions[i] - pivot));
}

}  // namespace

CameraSpec fit_camera(const CameraSpec& camera, const Scene& scene, const FitOptions& options) {
    const glm::vec3 right = glm::normalize(glm::vec3(camera.to_world[0]));
    const glm::vec3 up = glm::normalize(glm::vec3(camera.to_world[1]));
    const glm::vec3 back = glm::normalize(glm::vec3(camera.to_world[2]));
    const glm::vec3 origin = pivot_of(scene);
    constexpr float lowest = -std::numeric_limits<float>::max();
    CameraSpec out = camera;
    bool any = false;
    if (camera.projection == Projection::perspective) {
        // With the camera at origin + a right + b up + d back, a point at (x, y, z) in that
        // basis is in view when |x - a| <= tx (d - z) and |y - b| <= ty (d - z). The planes
        // touch the outermost points when a + tx d = max(x + tx z) and -a + tx d =
        // max(-x + tx z): solved for a and d per axis; the larger d wins, the other axis is
        // centred at its own solution.
        const float ty = options.fill * std::tan(0.5f * camera.yfov);
        const float tx = ty * options.aspect;
        float px = lowest, qx = lowest, py = lowest, qy = lowest;
        for_each_vertex(scene, options.turns, [&](const glm::vec3& p) {
            const glm::vec3 v = p - origin;
            const float x = glm::dot(v, right), y = glm::dot(v, up), z = glm::dot(v, back);
            px = std::max(px, x + tx * z);
            qx = std::max(qx, -x + tx * z);
            py = std::max(py, y + ty * z);
            qy = std::max(qy, -y + ty * z);
            any = true;
        });
        if (!any) return camera;
        const float d = std::max((px + qx) / (2.0f * tx), (py + qy) / (2.0f * ty));
        const glm::vec3 eye = origin + 0.5f * (px - qx) * right + 0.5f * (py - qy) * up + d * back;
        out.to_world[3] = glm::vec4(eye, 1.0f);
        return out;
    }
    // Orthographic: the extents in the view plane give the centre and the magnification; the
    // camera plane goes just in front of the nearest point.
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(lowest);
    for_each_vertex(scene, options.turns, [&](const glm::vec3& p) {
        const glm::vec3 v = p - origin;
        const glm::vec3 c(glm::dot(v, right), glm::dot(v, up), glm::dot(v, back));
        lo = glm::min(lo, c);
        hi = glm::max(hi, c);
        any = true;
    });
    if (!any) return camera;
    const glm::vec3 half = 0.5f * (hi - lo) / options.fill;
    out.ymag = std::max({half.y, half.x / options.aspect, 1e-30f});
    out.xmag = out.ymag * options.aspect;
    const glm::vec3 mid = 0.5f * (hi + lo);
    const float margin = std::max(hi.z - lo.z, std::max(half.x, half.y)) * 0.01f + 1e-30f;
    const glm::vec3 eye = origin + mid.x * right + mid.y * up + (hi.z + margin) * back;
    out.to_world[3] = glm::vec4(eye, 1.0f);
    return out;
}

CameraSpec framing_camera(const Scene& scene, const FitOptions& options) {
    CameraSpec cam;
    cam.name = "(auto)";
    cam.yfov = 0.6981317f;  // 40 degrees.
    const glm::vec3 back = glm::normalize(glm::vec3(0.35f, 0.3f, 1.0f));
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), back));
    const glm::vec3 up = glm::cross(back, right);
    cam.to_world = glm::mat4(glm::vec4(right, 0), glm::vec4(up, 0), glm::vec4(back, 0),
                             glm::vec4(pivot_of(scene) + 3.0f * back, 1));
    return fit_camera(cam, scene, options);
}

CameraSpec orbit_camera(const CameraSpec& camera, const Scene& scene, float radians) {
    const glm::vec3 pivot = pivot_of(scene);
    const glm::mat4 turn = glm::translate(glm::mat4(1.0f), pivot) *
                           glm::rotate(glm::mat4(1.0f), radians, glm::vec3(0, 1, 0)) *
                           glm::translate(glm::mat4(1.0f), -pivot);
    CameraSpec out = camera;
    out.to_world = turn * camera.to_world;
    return out;
}

}  // namespace glint
