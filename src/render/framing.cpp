#include "render/framing.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <vector>

#include "geometry/transform.h"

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
    // Each vertex once, however many triangles share it; an instanced mesh's at every instance.
    auto used_vertices = [](const Geometry& g) {
        std::vector<bool> used(g.positions.size(), false);
        for (const auto& t : g.triangles) used[t.x] = used[t.y] = used[t.z] = true;
        return used;
    };
    auto visit_all = [&](const Geometry& g, const std::vector<bool>& used, const glm::mat4& m) {
        for (std::size_t i = 0; i < used.size(); ++i)
            if (used[i]) {
                const glm::vec3 p = transform_point(m, g.positions[i]);
                for (const glm::mat3& r : rotations) visit(pivot + r * (p - pivot));
            }
    };
    visit_all(scene, used_vertices(scene), glm::mat4(1.0f));
    std::vector<std::vector<bool>> used_by_mesh;
    for (const Geometry& mesh : scene.instanced_meshes) used_by_mesh.push_back(used_vertices(mesh));
    for (const Instance& instance : scene.instances)
        visit_all(scene.instanced_meshes[instance.mesh], used_by_mesh[instance.mesh],
                  instance.to_world);
}

}  // namespace

PoseFit::PoseFit(const CameraSpec& camera, const FitOptions& options)
    : camera_(camera),
      options_(options),
      right_(glm::normalize(glm::vec3(camera.to_world[0]))),
      up_(glm::normalize(glm::vec3(camera.to_world[1]))),
      back_(glm::normalize(glm::vec3(camera.to_world[2]))) {
    // With the camera at origin + a right + b up + d back, a point at (x, y, z) in that basis
    // is in view when |x - a| <= tx (d - z) and |y - b| <= ty (d - z).
    ty_ = options.fill * std::tan(0.5f * camera.yfov);
    tx_ = ty_ * options.aspect;
}

void PoseFit::add(const Scene& scene) {
    // The origin only names the points: any one gives the same fit, up to rounding. The first
    // pose's centre is kept, so that adding poses in the same order gives the same bits.
    if (!origin_) origin_ = pivot_of(scene);
    const glm::vec3 origin = *origin_;
    for_each_vertex(scene, options_.turns, [&](const glm::vec3& p) {
        const glm::vec3 v = p - origin;
        const float x = glm::dot(v, right_), y = glm::dot(v, up_), z = glm::dot(v, back_);
        if (camera_.projection == Projection::perspective) {
            px_ = std::max(px_, x + tx_ * z);
            qx_ = std::max(qx_, -x + tx_ * z);
            py_ = std::max(py_, y + ty_ * z);
            qy_ = std::max(qy_, -y + ty_ * z);
        } else {
            lo_ = glm::min(lo_, glm::vec3(x, y, z));
            hi_ = glm::max(hi_, glm::vec3(x, y, z));
        }
        any_ = true;
    });
}

CameraSpec PoseFit::camera() const {
    if (!any_) return camera_;
    CameraSpec out = camera_;
    const glm::vec3 origin = *origin_;
    if (camera_.projection == Projection::perspective) {
        // The planes touch the outermost points when a + tx d = max(x + tx z) and -a + tx d =
        // max(-x + tx z): solved for a and d per axis; the larger d wins, the other axis is
        // centred at its own solution.
        const float d = std::max((px_ + qx_) / (2.0f * tx_), (py_ + qy_) / (2.0f * ty_));
        const glm::vec3 eye =
            origin + 0.5f * (px_ - qx_) * right_ + 0.5f * (py_ - qy_) * up_ + d * back_;
        out.to_world[3] = glm::vec4(eye, 1.0f);
        return out;
    }
    // Orthographic: the extents in the view plane give the centre and the magnification; the
    // camera plane goes just in front of the nearest point.
    const glm::vec3 half = 0.5f * (hi_ - lo_) / options_.fill;
    out.ymag = std::max({half.y, half.x / options_.aspect, 1e-30f});
    out.xmag = out.ymag * options_.aspect;
    const glm::vec3 mid = 0.5f * (hi_ + lo_);
    const float margin = std::max(hi_.z - lo_.z, std::max(half.x, half.y)) * 0.01f + 1e-30f;
    const glm::vec3 eye = origin + mid.x * right_ + mid.y * up_ + (hi_.z + margin) * back_;
    out.to_world[3] = glm::vec4(eye, 1.0f);
    return out;
}

CameraSpec fit_camera(const CameraSpec& camera, const Scene& scene, const FitOptions& options) {
    PoseFit fit(camera, options);
    fit.add(scene);
    return fit.camera();
}

CameraSpec automatic_camera() {
    CameraSpec cam;
    cam.name = "(auto)";
    cam.yfov = 0.6981317f;  // 40 degrees.
    const glm::vec3 back = glm::normalize(glm::vec3(0.35f, 0.3f, 1.0f));
    const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), back));
    const glm::vec3 up = glm::cross(back, right);
    cam.to_world =
        glm::mat4(glm::vec4(right, 0), glm::vec4(up, 0), glm::vec4(back, 0), glm::vec4(0, 0, 0, 1));
    return cam;
}

CameraSpec framing_camera(const Scene& scene, const FitOptions& options) {
    CameraSpec cam = automatic_camera();
    // Where it stands when the scene has no triangles to fit.
    cam.to_world[3] = glm::vec4(pivot_of(scene) + 3.0f * glm::vec3(cam.to_world[2]), 1);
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
