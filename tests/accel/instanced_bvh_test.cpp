#include "accel/instanced_bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <random>

#include "accel/wide_bvh.h"
#include "geometry/transform.h"
#include "random_soup.h"

namespace glint {
namespace {

/// A scene of world triangles and copies of one mesh under rotations, non-uniform scales,
/// mirrors and translations, and the same copies written out as world triangles.
struct InstancedSoup {
    std::vector<Triangle> world, mesh, flat;
    std::vector<Instance> instances;

    explicit InstancedSoup(unsigned seed, int copies) {
        world = random_soup(60, seed, 0.2f);
        for (Triangle& t : world) t = {3.0f * t.p0, 3.0f * t.p1, 3.0f * t.p2};
        mesh = random_soup(300, seed + 1, 0.15f);
        std::mt19937 gen(seed + 2);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        for (int k = 0; k < copies; ++k) {
            const glm::quat q = glm::normalize(glm::quat(u(gen), u(gen), u(gen), u(gen)));
            glm::vec3 scale(0.9f + 0.6f * u(gen), 0.9f + 0.6f * u(gen), 0.9f + 0.6f * u(gen));
            if (k % 3 == 1) scale.x = -scale.x;  // Mirrored.
            const glm::mat4 m = glm::scale(
                glm::translate(glm::mat4(1.0f), 3.0f * glm::vec3(u(gen), u(gen), u(gen))) *
                    glm::mat4_cast(q),
                scale);
            instances.push_back({0, m});
        }
        flat = world;
        for (const Instance& instance : instances) {
            const VertexTransform map(instance.to_world);
            // Written out as the flattened scene writes them: front-wound.
            for (const Triangle& t : mesh) flat.push_back(map.triangle(t));
        }
    }

    Aabb mesh_bounds() const {
        Aabb b;
        for (const Triangle& t : mesh) b.extend(bounds_of(t));
        return b;
    }
};

Ray random_ray(std::mt19937& gen) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    return {{5 * u(gen), 5 * u(gen), 5 * u(gen)},
            glm::normalize(glm::vec3{u(gen), u(gen), u(gen)})};
}

TEST(InstancedBvh, FindsWhatTheFlattenedTrianglesGive) {
    const InstancedSoup soup(7, 24);
    const WideBvh world(soup.world), mesh(soup.mesh), flat(soup.flat);
    const Aabb bounds[] = {soup.mesh_bounds()};
    const InstancedBvh instanced(&world, {&mesh}, bounds, soup.instances);
    std::mt19937 gen(11);
    const int rays = 20000;
    int hits = 0, instance_hits = 0, differ = 0, skips = 0;
    for (int i = 0; i < rays; ++i) {
        Ray ray = random_ray(gen);
        if (i % 3 == 0) ray.t_max = 4.0f;
        const std::optional<Hit> a = flat.intersect(ray), b = instanced.intersect(ray);
        ASSERT_EQ(instanced.occluded(ray), b.has_value()) << "ray " << i;
        // The two compute the same surface by different roundings: a grazing ray may tell them
        // apart, and nothing else may.
        if (a.has_value() != b.has_value()) {
            ++differ;
            continue;
        }
        if (!a) continue;
        ++hits;
        const uint32_t n = uint32_t(soup.mesh.size()), w = uint32_t(soup.world.size());
        const uint32_t flat_prim =
            b->instance == no_instance ? b->prim : w + b->instance * n + b->prim;
        if (a->prim != flat_prim) {
            ++differ;
            continue;
        }
        EXPECT_NEAR(a->t, b->t, 1e-5f * (1.0f + a->t)) << "ray " << i;
        // Skipping the triangle hit skips it in its instance (or among the world's own) alone:
        // as skipping it among the flattened triangles does.
        Ray flat_skip = ray;
        flat_skip.skip_prim = flat_prim;
        const std::optional<Hit> next_a = flat.intersect(flat_skip),
                                 next_b = instanced.intersect(leaving(ray, *b));
        if (next_a.has_value() != next_b.has_value()) {
            ++differ;
        } else if (next_a) {
            const uint32_t next_flat = next_b->instance == no_instance
                                           ? next_b->prim
                                           : w + next_b->instance * n + next_b->prim;
            ++(next_a->prim == next_flat ? skips : differ);
        }
        if (b->instance == no_instance) continue;
        ++instance_hits;
        // A mirrored copy is written out with corners 1 and 2 swapped.
        const bool swapped = VertexTransform(soup.instances[b->instance].to_world).mirrored;
        EXPECT_NEAR(a->u, swapped ? b->v : b->u, 1e-4f) << "ray " << i;
        EXPECT_NEAR(a->v, swapped ? b->u : b->v, 1e-4f) << "ray " << i;
    }
    EXPECT_GT(instance_hits, rays / 10);
    EXPECT_GT(hits - instance_hits, rays / 100);  // The world triangles are hit too.
    EXPECT_LT(differ, rays / 1000);
    EXPECT_GT(skips, hits / 3);
}

TEST(InstancedBvh, CopiesInOnePlaceGoToTheLowestInstanceWhateverTheOrder) {
    // Instances 1 and 3 coincide, as do 0 and 2 elsewhere: every hit on them is exactly as near,
    // and must name the lower one.
    const std::vector<Triangle> mesh = random_soup(200, 3, 0.2f);
    const glm::mat4 a = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0));
    const glm::mat4 b =
        glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(4, 0, 0)), 0.5f, glm::vec3(0, 1, 0));
    const std::vector<Instance> instances = {{0, b}, {0, a}, {0, b}, {0, a}};
    const WideBvh bvh(mesh);
    Aabb box;
    for (const Triangle& t : mesh) box.extend(bounds_of(t));
    const Aabb bounds[] = {box};
    const InstancedBvh instanced(nullptr, {&bvh}, bounds, instances);
    std::mt19937 gen(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits_a = 0, hits_b = 0;
    for (int i = 0; i < 4000; ++i) {
        // At a point near one of the two places, from 6 away.
        const glm::vec3 target =
            glm::vec3(i % 2 ? 4.0f : 0.0f, 0, 0) + 0.8f * glm::vec3(u(gen), u(gen), u(gen));
        const glm::vec3 dir = glm::normalize(glm::vec3(u(gen), u(gen), u(gen)));
        const Ray ray{target - 6.0f * dir, dir};
        const std::optional<Hit> h = instanced.intersect(ray);
        if (!h) continue;
        ASSERT_TRUE(h->instance == 0 || h->instance == 1) << "ray " << i << ": " << h->instance;
        (h->instance == 1 ? hits_a : hits_b)++;
        // Skipping that triangle of that instance leaves the same triangle of its copy.
        const std::optional<Hit> copy = instanced.intersect(leaving(ray, *h));
        ASSERT_TRUE(copy) << "ray " << i;
        EXPECT_EQ(copy->instance, h->instance + 2) << "ray " << i;
        EXPECT_EQ(copy->prim, h->prim) << "ray " << i;
        EXPECT_EQ(copy->t, h->t) << "ray " << i;
    }
    EXPECT_GT(hits_a, 500);
    EXPECT_GT(hits_b, 500);
}

TEST(InstancedBvh, MissesWithoutInstancesAndRefusesBrokenRays) {
    const std::vector<Triangle> mesh = random_soup(50, 2);
    const WideBvh bvh(mesh);
    const Aabb bounds[] = {Aabb{}};
    const InstancedBvh none(nullptr, {&bvh}, bounds, {});
    EXPECT_FALSE(none.intersect(Ray{{0, 0, -5}, {0, 0, 1}}));
    const Aabb box[] = {{{-1, -1, -1}, {1, 1, 1}}};
    const std::vector<Instance> one = {{0, glm::mat4(1.0f)}};
    const InstancedBvh instanced(nullptr, {&bvh}, box, one);
    const float nan = std::nanf("");
    EXPECT_FALSE(instanced.intersect(Ray{{nan, 0, -5}, {0, 0, 1}}));
    EXPECT_FALSE(instanced.occluded(Ray{{0, 0, -5}, {0, nan, 1}}));
    EXPECT_GE(instanced.memory_bytes(), bvh.memory_bytes() + sizeof(glm::mat4));
}

}  // namespace
}  // namespace glint
