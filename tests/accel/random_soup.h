#pragma once

// Random triangle soups for the BVH tests.

#include <random>
#include <vector>

#include "geometry/triangle.h"

namespace glint {

/// n triangles of about `size` scattered in [-1, 1]^3.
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

/// n long thin triangles (slivers `length` long, a hundredth as wide) at random places and
/// angles in [-1, 1]^3: mostly empty boxes, the case pre-splitting is for.
inline std::vector<Triangle> sliver_soup(int n, unsigned seed, float length = 0.8f) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Triangle> tris;
    for (int i = 0; i < n; ++i) {
        const glm::vec3 base{u(gen), u(gen), u(gen)};
        const glm::vec3 along{u(gen), u(gen), u(gen)}, across{u(gen), u(gen), u(gen)};
        tris.push_back({base, base + 0.01f * length * across, base + length * along});
    }
    return tris;
}

}  // namespace glint
