#include "render/area_lights.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "geometry/ray_offset.h"
#include "image/luminance.h"

namespace glint {
namespace {

/// The emission a triangle's material could give, for choosing lights; textures are left out
/// (they modulate the estimate, not its correctness).
float emitted_luminance(const Material& m) {
    return luminance(m.emissive_factor * m.emissive_strength);
}

}  // namespace

AreaLights::AreaLights(const Scene& scene) : scene_(scene) {
    std::vector<float> power;
    for (uint32_t i = 0; i < scene.triangles.size(); ++i) {
        const float radiance = emitted_luminance(scene.materials[scene.triangle_materials[i]]);
        if (!(radiance > 0.0f)) continue;
        const Triangle t = scene.triangle(i);
        const float area = 0.5f * glm::length(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
        if (!(area > 0.0f) || !std::isfinite(area)) continue;
        prims_.push_back(i);
        power.push_back(radiance * area);
    }
    if (prims_.empty()) return;
    double total = 0;
    for (float p : power) total += p;
    pdf_by_prim_.assign(scene.triangles.size(), 0.0f);
    double running = 0;
    for (std::size_t k = 0; k < prims_.size(); ++k) {
        running += power[k];
        cdf_.push_back(float(running / total));
        const Triangle t = scene.triangle(prims_[k]);
        const float area = 0.5f * glm::length(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
        pdf_by_prim_[prims_[k]] = float(power[k] / total) / area;
    }
    cdf_.back() = 1.0f;
}

AreaLightSample AreaLights::sample(float u_pick, glm::vec2 u_point) const {
    const std::size_t k = std::min<std::size_t>(
        std::upper_bound(cdf_.begin(), cdf_.end(), u_pick) - cdf_.begin(), prims_.size() - 1);
    const uint32_t prim = prims_[k];
    const Triangle t = scene_.triangle(prim);
    // Uniform on the triangle: the square-root warp of Shirley and Chiu.
    const float r = std::sqrt(u_point.x);
    const float b1 = r * (1.0f - u_point.y), b2 = r * u_point.y, b0 = 1.0f - b1 - b2;
    AreaLightSample s;
    s.position = b0 * t.p0 + b1 * t.p1 + b2 * t.p2;
    s.position_error = barycentric_error(t.p0, t.p1, t.p2, b0, b1, b2);
    s.normal = glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
    s.u = b1;
    s.v = b2;
    s.prim = prim;
    s.pdf_area = pdf_by_prim_[prim];
    return s;
}

float AreaLights::pdf_area(uint32_t prim) const {
    return pdf_by_prim_.empty() ? 0.0f : pdf_by_prim_[prim];
}

}  // namespace glint
