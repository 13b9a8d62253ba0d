#include "render/area_lights.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "geometry/transform.h"
#include "image/luminance.h"
#include "render/surface.h"

namespace glint {
namespace {

/// The emission a triangle's material could give, for choosing lights; textures are left out
/// (they modulate the estimate, not its correctness).
float emitted_luminance(const Material& m) {
    return luminance(m.emissive_factor * m.emissive_strength);
}

float area_of(const Triangle& t) {
    return 0.5f * glm::length(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
}

}  // namespace

std::size_t AreaLights::bytes_for(const Scene& scene) {
    auto emissive = [&](const Geometry& g) {
        return std::size_t(std::count_if(
            g.triangle_materials.begin(), g.triangle_materials.end(),
            [&](uint32_t m) { return emitted_luminance(scene.materials[m]) > 0.0f; }));
    };
    std::size_t n = emissive(scene);
    std::vector<std::size_t> per_mesh;
    for (const Geometry& mesh : scene.instanced_meshes) per_mesh.push_back(emissive(mesh));
    for (const Instance& instance : scene.instances) n += per_mesh[instance.mesh];
    return n * (sizeof(Emitter) + sizeof(float) + sizeof(float));
}

AreaLights::AreaLights(const Scene& scene) : scene_(scene) {
    std::vector<float> power;
    auto add = [&](const Triangle& t, uint32_t prim, uint32_t instance, bool mirrored, float l) {
        const float area = area_of(t);
        if (!(area > 0.0f) || !std::isfinite(area)) return;
        lights_.push_back({t, glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0)), 0.0f, prim,
                           instance, mirrored});
        power.push_back(l * area);
    };
    for (uint32_t i = 0; i < scene.triangles.size(); ++i) {
        const float radiance = emitted_luminance(scene.materials[scene.triangle_materials[i]]);
        if (radiance > 0.0f) add(scene.triangle(i), i, no_instance, false, radiance);
    }
    for (uint32_t k = 0; k < scene.instances.size(); ++k) {
        const Instance& instance = scene.instances[k];
        const Geometry& mesh = scene.instanced_meshes[instance.mesh];
        const VertexTransform map(instance.to_world);
        for (uint32_t i = 0; i < mesh.triangles.size(); ++i) {
            const float radiance = emitted_luminance(scene.materials[mesh.triangle_materials[i]]);
            if (radiance > 0.0f) add(map.triangle(mesh.triangle(i)), i, k, map.mirrored, radiance);
        }
    }
    if (lights_.empty()) return;
    double total = 0;
    for (float p : power) total += p;
    inverse_total_ = 1.0 / total;
    double running = 0;
    for (float p : power) {
        running += p;
        cdf_.push_back(float(running / total));
    }
    cdf_.back() = 1.0f;
    for (Emitter& e : lights_) e.pdf_area = pdf_area(Hit{0.0f, 0.0f, 0.0f, e.prim, e.instance});
}

AreaLightSample AreaLights::sample(float u_pick, glm::vec2 u_point) const {
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(cdf_.begin(), cdf_.end(), u_pick) - cdf_.begin(), lights_.size() - 1);
    const Emitter& e = lights_[k];
    const Triangle& t = e.corners;
    // Uniform on the triangle: the square-root warp of Shirley and Chiu.
    const float r = std::sqrt(u_point.x);
    const float b1 = r * (1.0f - u_point.y), b2 = r * u_point.y, b0 = 1.0f - b1 - b2;
    AreaLightSample s;
    s.position = b0 * t.p0 + b1 * t.p1 + b2 * t.p2;
    s.position_error = barycentric_error(t.p0, t.p1, t.p2, b0, b1, b2);
    s.normal = e.normal;
    s.hit =
        e.mirrored ? Hit{0.0f, b2, b1, e.prim, e.instance} : Hit{0.0f, b1, b2, e.prim, e.instance};
    s.pdf_area = e.pdf_area;
    return s;
}

float AreaLights::pdf_area(const Hit& hit) const {
    if (lights_.empty()) return 0.0f;
    return float(double(emitted_luminance(scene_.materials[hit_material(scene_, hit)])) *
                 inverse_total_);
}

}  // namespace glint
