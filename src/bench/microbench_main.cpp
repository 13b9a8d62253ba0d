// glint-microbench: Google Benchmark timings of the ray-tracing kernels in isolation: the
// triangle test (reference, production scalar, SSE packet of four), the 8-wide node test (SSE
// halves, AVX2) and whole traversals (binary BVH oracle, wide BVH) over a random soup.

#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>
#include <random>
#include <vector>

#include "accel/bvh.h"
#include "accel/wide_bvh.h"
#include "accel/wide_bvh_kernels.h"
#include "geometry/triangle.h"

namespace glint {
namespace {

constexpr int cases = 1024;  // Power of two: the loops wrap with a mask.

/// Triangles near the origin and rays aimed near them (about half hit).
struct Cases {
    std::vector<Triangle> triangles;
    std::vector<Ray> rays;
};

Cases make_cases() {
    std::mt19937 gen(1);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Cases c;
    for (int i = 0; i < cases; ++i) {
        const Triangle t{
            {u(gen), u(gen), u(gen)}, {u(gen), u(gen), u(gen)}, {u(gen), u(gen), u(gen)}};
        const glm::vec3 origin{4 * u(gen), 4 * u(gen), 4 * u(gen)};
        const glm::vec3 target = (t.p0 + t.p1 + t.p2) / 3.0f + 0.4f * glm::vec3{u(gen), u(gen), 0};
        c.triangles.push_back(t);
        c.rays.push_back({origin, glm::normalize(target - origin)});
    }
    return c;
}

wide::SimdRay simd_ray(const Ray& ray) {
    return wide::make_simd_ray(ray);
}

void triangle_reference(benchmark::State& state) {
    const Cases c = make_cases();
    int i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(intersect_reference(c.triangles[i], c.rays[i]));
        i = (i + 1) & (cases - 1);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(triangle_reference);

void triangle_scalar(benchmark::State& state) {
    const Cases c = make_cases();
    std::vector<PreparedTriangle> prepared;
    std::vector<RayFrame> frames;
    for (int i = 0; i < cases; ++i) {
        prepared.push_back(prepare(c.triangles[i]));
        frames.push_back(make_ray_frame(c.rays[i]));
    }
    int i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(intersect(prepared[i], frames[i], 0.0f, c.rays[i].t_max));
        i = (i + 1) & (cases - 1);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(triangle_scalar);

/// Four triangles per call, one ray: items are triangle tests, comparable with the above.
void triangle_packet4(benchmark::State& state) {
    const Cases c = make_cases();
    std::vector<WideBvh::Packet> packets(cases / 4);
    for (int i = 0; i < cases; ++i) packets[i / 4].set_lane(i % 4, c.triangles[i]);
    std::vector<wide::SimdRay> rays;
    for (const Ray& r : c.rays) rays.push_back(simd_ray(r));
    const float t_min = 0.0f, t_max = INFINITY;
    int i = 0;
    for (auto _ : state) {
        wide::F4 t{}, u{}, v{};
        benchmark::DoNotOptimize(
            wide::intersect_lanes(&packets[i / 4], rays[i].tri, 0xf, t_min, t_max, t, u, v));
        benchmark::DoNotOptimize(t.v);
        i = (i + 4) & (cases - 1);
    }
    state.SetItemsProcessed(4 * state.iterations());
}
BENCHMARK(triangle_packet4);

/// Random 8-wide nodes of small boxes around the origin.
std::vector<WideBvh::Node> random_nodes() {
    std::mt19937 gen(2);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<WideBvh::Node> nodes(cases / 8);
    for (auto& n : nodes)
        for (int k = 0; k < WideBvh::width; ++k)
            for (int a = 0; a < 3; ++a) {
                const float centre = u(gen), half = 0.3f * (u(gen) + 1.0f);
                n.lo[a][k] = centre - half;
                n.hi[a][k] = centre + half;
            }
    return nodes;
}

void node_sse(benchmark::State& state) {
    const Cases c = make_cases();
    const std::vector<WideBvh::Node> nodes = random_nodes();
    std::vector<wide::SimdRay> rays;
    for (const Ray& r : c.rays) rays.push_back(simd_ray(r));
    alignas(32) float enter[WideBvh::width];
    int i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(wide::slab8_sse(nodes[i & 127], rays[i], 0.0f, INFINITY, enter));
        i = (i + 1) & (cases - 1);
    }
    state.SetItemsProcessed(WideBvh::width * state.iterations());
}
BENCHMARK(node_sse);

#ifdef __AVX2__
void node_avx2(benchmark::State& state) {
    const Cases c = make_cases();
    const std::vector<WideBvh::Node> nodes = random_nodes();
    std::vector<wide::SimdRay> rays;
    for (const Ray& r : c.rays) rays.push_back(simd_ray(r));
    alignas(32) float enter[WideBvh::width];
    int i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(wide::slab8_avx2(nodes[i & 127], rays[i], 0.0f, INFINITY, enter));
        i = (i + 1) & (cases - 1);
    }
    state.SetItemsProcessed(WideBvh::width * state.iterations());
}
BENCHMARK(node_avx2);

#endif

/// Whole nearest-hit traversals of random rays through a soup of state.range(0) triangles.
template <typename Accel>
void traversal(benchmark::State& state) {
    std::mt19937 gen(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<Triangle> soup;
    const float size = 2.0f / std::cbrt(float(state.range(0)));
    for (int i = 0; i < state.range(0); ++i) {
        const glm::vec3 c{u(gen), u(gen), u(gen)};
        soup.push_back({c + size * glm::vec3{u(gen), u(gen), u(gen)},
                        c + size * glm::vec3{u(gen), u(gen), u(gen)},
                        c + size * glm::vec3{u(gen), u(gen), u(gen)}});
    }
    const Accel accel(soup);
    std::vector<Ray> rays;
    for (int i = 0; i < cases; ++i)
        rays.push_back(
            {{u(gen), u(gen), u(gen)}, glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})});
    int i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(accel.intersect(rays[i]));
        i = (i + 1) & (cases - 1);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(traversal<Bvh>)->Arg(1000)->Arg(100000);
BENCHMARK(traversal<WideBvh>)->Arg(1000)->Arg(100000);

}  // namespace
}  // namespace glint

BENCHMARK_MAIN();
