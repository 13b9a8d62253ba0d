#include "render/environment.h"

#include "render/environment_map.h"
#include "render/sampling.h"

namespace glint {

Environment::Environment(const glm::vec3& radiance) : radiance_(radiance) {}

Environment Environment::equirect(const RgbaImage& image, const EnvironmentPlacement& placement) {
    Environment env;
    auto map = std::make_shared<const EnvironmentMap>(image, placement);
    if (!map->is_black()) env.map_ = std::move(map);
    return env;
}

glm::vec3 Environment::eval(const glm::vec3& dir) const {
    return map_ ? map_->eval(dir) : radiance_;
}

EnvSample Environment::sample(glm::vec2 u) const {
    if (map_) return map_->sample(u);
    EnvSample s;
    if (is_black()) return s;
    s.wi = sample_uniform_sphere(u);
    s.radiance = radiance_;
    s.pdf = 1.0f / (4.0f * pi);
    return s;
}

float Environment::pdf(const glm::vec3& dir) const {
    if (map_) return map_->pdf(dir);
    return is_black() ? 0.0f : 1.0f / (4.0f * pi);
}

glm::vec3 Environment::integral() const {
    return map_ ? map_->integral() : 4.0f * pi * radiance_;
}

}  // namespace glint
