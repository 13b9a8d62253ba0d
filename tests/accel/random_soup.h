#pragma once

// Random triangle soups for the BVH tests: n triangles of about `size` scattered in [-1, 1]^3.

#include <random>
#include <vector>

#include "geometry/triangle.h"

namespace glint {

inline std::vector<Triangle> random_soup(int n, unsigned seed, float size = 0.1f) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Triangle> tris;
    for (int i = 0; i < n; ++i) {
        const glm::vec3 c{u(gen), u(gen), u(gen)};
        tris.push_back({c + size * glm::vec3{u(gen), u(gen), u(gen)},
                        c + size * glm::vec3{u(gen), u(gen), u(gen)},
                        c + size * glm::vec3{u(gen), u(gen), u(gen)}});
    }
    return tris;
}

}  // namespace glint
