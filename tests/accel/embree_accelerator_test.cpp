// EmbreeAccelerator, the yardstick of `glint bench`: its robust mode must reach Embree. The
// evidence is a leak: Embree's default mode lets rays aimed at a vertex where many triangles
// meet slip through the mesh, its robust mode does not, and neither does glint's kernel.

#include "accel/embree_accelerator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "accel/wide_bvh.h"

namespace glint {
namespace {

/// `n` triangles around a shared centre vertex, in a tilted plane, rim at radius 3.3: a closed
/// disc, so every ray towards its inside must hit it.
std::vector<Triangle> fan(int n) {
    const glm::vec3 centre{0.1234567f, -0.3456789f, 5.0f};
    auto on_plane = [](float x, float y) { return glm::vec3{x, y, 5.0f + 0.37f * x - 0.21f * y}; };
    std::vector<glm::vec3> rim;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * 3.14159265358979 * i / n;
        rim.push_back(
            on_plane(centre.x + float(3.3 * std::cos(a)), centre.y + float(3.3 * std::sin(a))));
    }
    std::vector<Triangle> out;
    for (int i = 0; i < n; ++i) out.push_back({centre, rim[i], rim[(i + 1) % n]});
    return out;
}

/// Rays from random origins below the fan towards its centre vertex (one in five) or a point of
/// a shared edge short of the rim; returns how many find no triangle.
template <class Accel>
int misses(const Accel& accel, const std::vector<Triangle>& tris, int rays) {
    std::mt19937 gen(1);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), along(0.0f, 0.9f);
    int missed = 0;
    for (int k = 0; k < rays; ++k) {
        const Triangle& t = tris[gen() % tris.size()];
        const float s = k % 5 == 0 ? 0.0f : along(gen);
        const glm::vec3 target = t.p0 + (t.p1 - t.p0) * s;  // p0 is the centre.
        const glm::vec3 origin{4 * u(gen), 4 * u(gen), -2 + u(gen)};
        missed += !accel.intersect(Ray{origin, target - origin}).has_value();
    }
    return missed;
}

TEST(EmbreeAccelerator, RobustModeDoesNotLeakAtASharedVertexWhereTheDefaultModeDoes) {
    const std::vector<Triangle> tris = fan(16);
    const int rays = 50000;
    EXPECT_EQ(misses(WideBvh(tris), tris, rays), 0);
    EXPECT_EQ(misses(EmbreeAccelerator(tris, {.robust = true}), tris, rays), 0);
    // Embree 3.13's default mode misses about one ray in 25 here; were the robust flag lost,
    // the two modes would agree.
    EXPECT_GT(misses(EmbreeAccelerator(tris), tris, rays), rays / 1000);
}

}  // namespace
}  // namespace glint
