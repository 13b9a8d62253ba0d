#include "render/environment_map.h"

#include <algorithm>
#include <cmath>

#include "image/luminance.h"
#include "render/equirect.h"
#include "render/sampling.h"

namespace glint {
namespace {

/// The image's colour times the intensity, with negative and non-finite values made black.
std::vector<glm::vec3> scaled_texels(const RgbaImage& image, float intensity) {
    std::vector<glm::vec3> out(image.pixels.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const float v = image.pixels[i][c] * intensity;
            out[i][c] = v > 0.0f && std::isfinite(v) ? v : 0.0f;
        }
    return out;
}

/// cos(theta) at the height + 1 row edges, theta = pi * row / height, exactly +-1 at the poles.
std::vector<float> row_edges(int height) {
    std::vector<float> c(std::size_t(height) + 1);
    for (int j = 0; j <= height; ++j) c[j] = float(std::cos(M_PI * double(j) / double(height)));
    c.front() = 1.0f;
    c.back() = -1.0f;
    if (height % 2 == 0) c[height / 2] = 0.0f;  // The horizon, exactly.
    return c;
}

/// Sampling weights: luminance x the texel's share of the sphere, so that no texel with any
/// radiance has zero probability (every weight is positive where a channel is).
std::vector<float> weights(const std::vector<glm::vec3>& texels, int width, int height,
                           const std::vector<float>& cos_theta) {
    std::vector<float> w(texels.size());
    for (int row = 0; row < height; ++row) {
        const float band = cos_theta[row] - cos_theta[row + 1];
        for (int col = 0; col < width; ++col) {
            const std::size_t i = std::size_t(row) * width + col;
            w[i] = luminance(texels[i]) * band;
        }
    }
    return w;
}

}  // namespace

EnvironmentMap::EnvironmentMap(const RgbaImage& image, const EnvironmentPlacement& placement)
    : width_(image.width),
      height_(image.height),
      texels_(scaled_texels(image, placement.intensity)),
      cos_theta_(row_edges(height_)),
      distribution_(weights(texels_, width_, height_, cos_theta_), width_, height_) {
    const double radians = double(placement.rotate_degrees) * M_PI / 180.0;
    cos_rotation_ = float(std::cos(radians));
    sin_rotation_ = float(std::sin(radians));
    glm::dvec3 sum(0.0);
    for (int row = 0; row < height_; ++row) {
        glm::dvec3 row_sum(0.0);
        for (int col = 0; col < width_; ++col)
            row_sum += glm::dvec3(texels_[std::size_t(row) * width_ + col]);
        sum += row_sum * double(texel_solid_angle(row));
    }
    integral_ = glm::vec3(sum);
}

glm::vec3 EnvironmentMap::to_map(const glm::vec3& d) const {
    return {cos_rotation_ * d.x - sin_rotation_ * d.z, d.y,
            sin_rotation_ * d.x + cos_rotation_ * d.z};
}

glm::vec3 EnvironmentMap::to_world(const glm::vec3& d) const {
    return {cos_rotation_ * d.x + sin_rotation_ * d.z, d.y,
            -sin_rotation_ * d.x + cos_rotation_ * d.z};
}

glm::ivec2 EnvironmentMap::texel_of(const glm::vec3& d) const {
    const glm::vec2 uv = direction_to_equirect(d);
    // Written so that NaN (a zero direction) lands on texel 0 instead of an undefined conversion.
    auto cell = [](float t, int n) {
        const float x = t * float(n);
        return x >= 0.0f ? std::min(int(std::min(x, float(n))), n - 1) : 0;
    };
    return {cell(uv.x, width_), cell(uv.y, height_)};
}

float EnvironmentMap::texel_solid_angle(int row) const {
    return 2.0f * pi / float(width_) * (cos_theta_[row] - cos_theta_[row + 1]);
}

glm::vec3 EnvironmentMap::eval(const glm::vec3& dir) const {
    const glm::ivec2 t = texel_of(to_map(dir));
    return texels_[std::size_t(t.y) * width_ + t.x];
}

EnvSample EnvironmentMap::sample(glm::vec2 u) const {
    const Sample2D s = distribution_.sample(u);
    EnvSample out;
    if (!(s.pdf > 0.0f)) return out;
    // Uniform in cos(theta) inside the row and in phi inside the column: uniform in solid angle.
    const float t = std::clamp(s.p.y * float(height_) - float(s.row), 0.0f, 1.0f);
    const float cos_theta = cos_theta_[s.row] + t * (cos_theta_[s.row + 1] - cos_theta_[s.row]);
    const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
    const float phi = 2.0f * pi * (s.p.x - 0.5f);
    out.wi = to_world({sin_theta * std::cos(phi), cos_theta, sin_theta * std::sin(phi)});
    // The cell's probability s.pdf / (width x height) spread over its solid angle.
    out.pdf = s.pdf / (float(width_) * float(height_) * texel_solid_angle(s.row));
    out.radiance = texels_[std::size_t(s.row) * width_ + s.col];
    return out;
}

float EnvironmentMap::pdf(const glm::vec3& dir) const {
    const glm::ivec2 t = texel_of(to_map(dir));
    const glm::vec2 centre((float(t.x) + 0.5f) / float(width_),
                           (float(t.y) + 0.5f) / float(height_));
    return distribution_.pdf(centre) / (float(width_) * float(height_) * texel_solid_angle(t.y));
}

}  // namespace glint
