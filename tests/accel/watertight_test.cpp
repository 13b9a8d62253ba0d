// Watertightness of the production intersector on whole closed meshes, through the BVH: rays
// from inside a closed, finely tessellated mesh towards its vertices and shared edges must all
// hit it. A ray that finds no triangle has slipped through a crack between two of them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "accel/bvh.h"

namespace glint {
namespace {

/// An indexed triangle mesh: triangles sharing an edge share its two vertices bit for bit.
struct Mesh {
    std::vector<glm::vec3> vertices;
    std::vector<glm::uvec3> faces;

    std::vector<Triangle> triangles() const {
        std::vector<Triangle> out;
        for (const glm::uvec3& f : faces)
            out.push_back({vertices[f.x], vertices[f.y], vertices[f.z]});
        return out;
    }
};

/// A UV sphere: `stacks` bands from pole to pole (one vertex per pole, where `slices` triangles
/// meet), `slices` segments around. Corners are computed in double and rounded once.
Mesh uv_sphere(const glm::dvec3& centre, double radius, int stacks, int slices) {
    Mesh m;
    const double pi = 3.14159265358979323846;
    m.vertices.push_back(glm::vec3(centre + glm::dvec3(0, radius, 0)));  // North pole.
    for (int i = 1; i < stacks; ++i) {
        const double theta = pi * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double phi = 2 * pi * j / slices;
            m.vertices.push_back(glm::vec3(
                centre + radius * glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                             std::sin(theta) * std::sin(phi))));
        }
    }
    m.vertices.push_back(glm::vec3(centre - glm::dvec3(0, radius, 0)));  // South pole.
    const uint32_t south = uint32_t(m.vertices.size() - 1);
    auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * slices + (j % slices)); };
    for (int j = 0; j < slices; ++j) {
        m.faces.push_back({0, ring(1, j + 1), ring(1, j)});
        m.faces.push_back({south, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
        for (int i = 1; i + 1 < stacks; ++i) {
            m.faces.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
            m.faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
        }
    }
    return m;
}

/// A closed tube along `axis` (unit) from `start`: `rings` + 1 rings of `segments` vertices and
/// a fan cap at each end. With few rings its side triangles are long needles.
Mesh capped_tube(const glm::dvec3& start, const glm::dmat3& frame, double length, double radius,
                 int rings, int segments) {
    Mesh m;
    const double pi = 3.14159265358979323846;
    auto at = [&](double along, double x, double y) {
        return glm::vec3(start + frame * glm::dvec3(x, y, along));
    };
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double phi = 2 * pi * j / segments;
            m.vertices.push_back(
                at(length * i / rings, radius * std::cos(phi), radius * std::sin(phi)));
        }
    const uint32_t first_cap = uint32_t(m.vertices.size());
    m.vertices.push_back(at(0, 0, 0));
    m.vertices.push_back(at(length, 0, 0));
    auto v = [&](int i, int j) { return uint32_t(i * segments + (j % segments)); };
    for (int j = 0; j < segments; ++j) {
        for (int i = 0; i < rings; ++i) {
            m.faces.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
            m.faces.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
        }
        m.faces.push_back({first_cap, v(0, j + 1), v(0, j)});
        m.faces.push_back({first_cap + 1, v(rings, j), v(rings, j + 1)});
    }
    return m;
}

/// Each undirected edge once; asserts that the mesh is closed (every edge has two faces).
std::vector<std::pair<uint32_t, uint32_t>> shared_edges(const Mesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> count;
    for (const glm::uvec3& f : m.faces)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = f[k], b = f[(k + 1) % 3];
            ++count[{std::min(a, b), std::max(a, b)}];
        }
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    for (const auto& [edge, n] : count) {
        EXPECT_EQ(n, 2) << "edge " << edge.first << "-" << edge.second << " is not shared";
        edges.push_back(edge);
    }
    return edges;
}

struct Tally {
    long rays = 0;
    long escapes = 0;
    long off_plane = 0;  ///< Hits whose point is not on the plane of the triangle reported.
};

/// A closed mesh in a BVH, and the rays shot at it.
class Target {
  public:
    explicit Target(const Mesh& mesh) : triangles_(mesh.triangles()), bvh_(triangles_) {}

    /// Shoots `per_point` rays at each point from random inside points; counts the rays that
    /// find no triangle and the hits that are not genuine.
    template <typename Inside>
    void shoot(const std::vector<glm::vec3>& points, int per_point, Inside inside,
               std::mt19937& gen, const char* what) {
        for (const glm::vec3& point : points)
            for (int r = 0; r < per_point; ++r) {
                const glm::vec3 origin = inside(gen);
                const Ray ray{origin, glm::normalize(point - origin)};
                ++tally.rays;
                const std::optional<Hit> hit = bvh_.intersect(ray);
                if (!hit) {
                    if (++tally.escapes <= 5)
                        ADD_FAILURE() << what << ": ray from (" << origin.x << ", " << origin.y
                                      << ", " << origin.z << ") to (" << point.x << ", " << point.y
                                      << ", " << point.z << ") escaped";
                } else if (!on_plane(ray, *hit)) {
                    ++tally.off_plane;
                }
            }
    }

    Tally tally;

  private:
    /// Whether origin + t dir lies on the plane of the triangle hit, in double precision, to
    /// within a few float steps of the coordinates involved. (It is not compared with the point
    /// aimed at: for a ray that grazes a needle, an error of one float step across the plane is
    /// thousands of steps along it, so t itself is only good to about 1e-4 there.)
    bool on_plane(const Ray& ray, const Hit& hit) const {
        const Triangle& tri = triangles_[hit.prim];
        const glm::dvec3 a(tri.p0), b(tri.p1), c(tri.p2), o(ray.origin), d(ray.dir);
        const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
        const glm::dvec3 p = o + double(hit.t) * d;
        const double scale = std::max({glm::length(a), glm::length(o), double(hit.t)});
        return std::abs(glm::dot(p - a, n)) <= 8 * std::numeric_limits<float>::epsilon() * scale;
    }

    std::vector<Triangle> triangles_;
    Bvh bvh_;
};

/// Every vertex, every edge midpoint computed in float as the corners are (0.5f * (a + b)),
/// and `per_edge` random float points a + s (b - a) of every edge, each shot `per_point` times.
template <typename Inside>
Tally shoot_vertices_and_edges(const Mesh& mesh, int per_point, int per_edge, Inside inside,
                               std::mt19937& gen, const std::vector<glm::vec3>& extra = {},
                               int per_extra = 0) {
    std::uniform_real_distribution<float> s(0.0f, 1.0f);
    std::vector<glm::vec3> midpoints, edge_points;
    for (const auto& [i, j] : shared_edges(mesh)) {
        const glm::vec3 a = mesh.vertices[i], b = mesh.vertices[j];
        midpoints.push_back(0.5f * (a + b));
        for (int k = 0; k < per_edge; ++k) edge_points.push_back(a + s(gen) * (b - a));
    }
    Target target(mesh);
    target.shoot(mesh.vertices, per_point, inside, gen, "vertex");
    target.shoot(midpoints, per_point, inside, gen, "edge midpoint");
    target.shoot(edge_points, per_point, inside, gen, "edge point");
    target.shoot(extra, per_extra, inside, gen, "extra point");
    return target.tally;
}

void report(const char* name, const Mesh& m, const Tally& t) {
    std::printf("%s: %zu triangles, %ld rays, %ld escaped, %ld hits off their plane\n", name,
                m.faces.size(), t.rays, t.escapes, t.off_plane);
    EXPECT_EQ(t.escapes, 0) << name;
    EXPECT_EQ(t.off_plane, 0) << name;
}

TEST(Watertight, UvSphereThroughTheBvh) {
    // Off the origin and not of unit size, so that the corners' floats are not special.
    const glm::dvec3 centre(0.37, -1.21, 2.53);
    const double radius = 3.1;
    const Mesh sphere = uv_sphere(centre, radius, 100, 120);
    ASSERT_GE(sphere.faces.size(), 20000u);
    std::mt19937 gen(7);
    // Inside points: uniform in the ball of half the radius.
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto inside = [&](std::mt19937& g) {
        glm::dvec3 p;
        do p = {u(g), u(g), u(g)};
        while (glm::dot(p, p) > 1.0);
        return glm::vec3(centre + 0.5 * radius * p);
    };
    // The poles, where 120 triangles meet in one vertex, get 20000 rays more each.
    const Tally tally = shoot_vertices_and_edges(
        sphere, 8, 2, inside, gen, {sphere.vertices.front(), sphere.vertices.back()}, 20000);
    report("UV sphere", sphere, tally);
    EXPECT_GE(tally.rays, 600000);
}

TEST(Watertight, LongThinTubeThroughTheBvh) {
    // Length 50, radius 0.01, 10 rings: side triangles 5 long and 0.001 wide (aspect 5000),
    // tilted off every axis; caps are fans of 64 slivers.
    const glm::dmat3 frame(glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, 3))));
    const glm::dvec3 start(-3.3, 1.7, 0.4);
    const double length = 50.0, radius = 0.01;
    const Mesh tube = capped_tube(start, frame, length, radius, 10, 64);
    std::mt19937 gen(11);
    // Inside points all along the tube (off the caps) within half the radius of its axis, so
    // that many rays run a long way at a grazing angle to the needles before they reach them.
    std::uniform_real_distribution<double> u(-1.0, 1.0), along(0.01, 0.99);
    auto inside = [&](std::mt19937& g) {
        glm::dvec2 p;
        do p = {u(g), u(g)};
        while (glm::dot(p, p) > 1.0);
        return glm::vec3(start + frame * glm::dvec3(0.5 * radius * p, length * along(g)));
    };
    const Tally tally = shoot_vertices_and_edges(tube, 64, 2, inside, gen);
    report("capped tube", tube, tally);
    EXPECT_GE(tally.rays, 400000);
}

}  // namespace
}  // namespace glint
