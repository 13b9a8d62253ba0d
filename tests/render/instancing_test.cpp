// Instances must shade exactly as the same copies written out as triangles of their own: the
// surface at a hit, the back faces that camera rays skip, the lights that next-event estimation
// samples, and so the whole image.

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "accel/wide_bvh.h"
#include "geometry/transform.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#include "render/scene_bvh.h"
#include "render/surface.h"
#include "scene_test_helpers.h"

namespace glint {
namespace {

/// A box [-0.5, 0.5]^3 with a face-normal, tangent and UV per corner of each face.
Geometry unit_box(uint32_t material) {
    Geometry g;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a)
        for (float side : {-1.0f, 1.0f}) {
            const glm::vec3 n = side * axes[a];
            const glm::vec3 t = axes[(a + 1) % 3], b = glm::cross(n, t);
            const uint32_t base = uint32_t(g.positions.size());
            for (const glm::vec2 c :
                 {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                g.positions.push_back(0.5f * (n + c.x * t + c.y * b));
                g.normals.push_back(n);
                g.tangents.push_back(glm::vec4(t, a == 1 ? -1.0f : 1.0f));
                g.texcoords0.push_back(0.5f * (c + 1.0f));
                g.texcoords1.push_back(0.25f * c);
                g.colors.push_back(glm::vec4(1));
            }
            for (const glm::uvec3 tri : {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)}) {
                g.triangles.push_back(tri + base);
                g.triangle_materials.push_back(material);
            }
        }
    for (std::size_t i = 0; i < g.triangles.size(); ++i) {
        const glm::uvec3 t = g.triangles[i];
        const Triangle c = g.triangle(i);
        g.triangle_uv_density.push_back(
            {uv_density(c, g.texcoords0[t.x], g.texcoords0[t.y], g.texcoords0[t.z]),
             uv_density(c, g.texcoords1[t.x], g.texcoords1[t.y], g.texcoords1[t.z])});
    }
    return g;
}

/// A floor of the scene's own, boxes placed by rotations, non-uniform scales and mirrors, and
/// two emissive panels (one mirrored) above them: instances of two meshes.
Scene instanced_scene() {
    Scene s;
    s.source = "instancing test";
    s.positions = {{-3, 0, -3}, {3, 0, -3}, {3, 0, 3}, {-3, 0, 3}};
    s.normals.assign(4, glm::vec3(0, 1, 0));
    s.tangents.assign(4, glm::vec4(1, 0, 0, 1));
    s.triangles = {{0, 2, 1}, {0, 3, 2}};
    s.triangle_materials = {0, 0};
    finish_test_scene(s);
    s.materials.resize(3);
    s.materials[0].base_color_factor = {0.8f, 0.8f, 0.8f, 1};
    s.materials[0].metallic_factor = 0.0f;
    s.materials[1].base_color_factor = {0.9f, 0.4f, 0.2f, 1};
    s.materials[1].metallic_factor = 0.0f;
    s.materials[1].roughness_factor = 0.4f;
    s.materials[2].emissive_factor = {4, 4, 3.5f};
    s.materials[2].double_sided = true;

    s.instanced_meshes.push_back(unit_box(1));
    Geometry panel = unit_box(2);
    s.instanced_meshes.push_back(panel);
    auto place = [](glm::vec3 at, float angle, glm::vec3 axis, glm::vec3 scale) {
        return glm::scale(glm::rotate(glm::translate(glm::mat4(1.0f), at), angle, axis), scale);
    };
    s.instances = {
        {0, place({-1.2f, 0.5f, 0}, 0.6f, {0, 1, 0}, {1, 1, 1})},
        {0, place({0.3f, 0.4f, 0.8f}, 0.9f, {1, 1, 0}, {0.6f, 0.8f, 1.3f})},
        {0, place({1.3f, 0.35f, -0.6f}, -0.4f, {0, 1, 0}, {-0.7f, 0.7f, 0.9f})},  // Mirrored.
        {1, place({-0.8f, 2.2f, 0.5f}, 0.3f, {1, 0, 0}, {1.2f, 0.05f, 0.8f})},
        {1, place({1.0f, 2.4f, -0.3f}, -0.2f, {0, 0, 1}, {-0.9f, 0.05f, 0.7f})},  // Mirrored.
    };
    for (const Instance& i : s.instances)
        s.bounds.extend(transform_box(i.to_world, {{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}));
    return s;
}

TEST(Instancing, FlattenedWritesEveryCopyAsTrianglesOfItsOwn) {
    const Scene s = instanced_scene();
    const Scene f = flattened(s);
    EXPECT_TRUE(f.instances.empty());
    EXPECT_EQ(f.triangles.size(), drawn_triangles(s));
    EXPECT_EQ(f.positions.size(), 4u + 5u * 24u);
    EXPECT_EQ(f.tangents.size(), f.positions.size());
    EXPECT_EQ(f.triangle_uv_density.size(), f.triangles.size());
}

TEST(Instancing, AHitOnAnInstanceHasTheSurfaceOfItsFlattenedCopy) {
    const Scene s = instanced_scene();
    const Scene f = flattened(s);
    SceneBvh bvh({}, BvhUpdate::automatic);
    const Accelerator& instanced = bvh.update(s);
    const WideBvh flat(geometry_triangles(f));
    std::mt19937 gen(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int compared = 0, mirrored = 0;
    for (int i = 0; i < 6000; ++i) {
        const glm::vec3 target(1.5f * u(gen), 1.2f + 1.2f * u(gen), 1.5f * u(gen));
        const glm::vec3 dir = glm::normalize(glm::vec3(u(gen), u(gen), u(gen)));
        const Ray ray{target - 6.0f * dir, dir};
        const std::optional<Hit> a = instanced.intersect(ray), b = flat.intersect(ray);
        if (!a || !b || a->instance == no_instance) continue;
        const uint32_t flat_prim = 2 + 12 * a->instance + a->prim;
        if (b->prim != flat_prim) continue;  // A grazing ray, told apart by rounding.
        ++compared;
        if (a->instance == 2 || a->instance == 4) ++mirrored;
        const SurfacePoint p = surface_at(s, ray, *a), q = surface_at(f, ray, *b);
        SCOPED_TRACE("ray " + std::to_string(i) + ", instance " + std::to_string(a->instance));
        // The two hits' barycentrics differ by the rounding of the two ray tests, so the points
        // may slide apart along the surface; off it, the instance's point may lie no farther
        // than its error bound says, or rays leaving it could hit the surface they start on.
        const glm::vec3 off = p.position - q.position;
        EXPECT_LE(std::abs(glm::dot(off, q.geometric_normal)),
                  glm::dot(glm::abs(q.geometric_normal), p.position_error));
        EXPECT_LT(glm::length(off), 1e-4f);
        EXPECT_LT(glm::length(p.shading_position - q.shading_position), 1e-4f);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(p.geometric_normal[k], q.geometric_normal[k], 1e-5f);
            EXPECT_NEAR(p.shading_normal[k], q.shading_normal[k], 1e-5f);
            EXPECT_NEAR(p.tangent[k], q.tangent[k], 1e-5f);
        }
        EXPECT_EQ(p.tangent.w, q.tangent.w);
        EXPECT_EQ(p.front_face, q.front_face);
        EXPECT_EQ(p.material, q.material);
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(p.texcoords[0][k], q.texcoords[0][k], 1e-4f);
            EXPECT_NEAR(p.texcoords[1][k], q.texcoords[1][k], 1e-4f);
            EXPECT_NEAR(p.uv_density[k], q.uv_density[k], 1e-5f * q.uv_density[k]);
        }
        // The error bound covers what moving in and out of the instance's space adds.
        for (int k = 0; k < 3; ++k) EXPECT_GE(p.position_error[k], q.position_error[k]);
        EXPECT_EQ(hit_material(s, *a), hit_material(f, *b));
        const Triangle ta = hit_triangle(s, *a), tb = hit_triangle(f, *b);
        EXPECT_LT(glm::length(ta.p1 - tb.p1) + glm::length(ta.p2 - tb.p2), 1e-5f);
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(mirrored, 100);
}

Film render_path(const Scene& scene, const Accelerator& accel) {
    const Tracer tracer(scene, accel);
    const Environment env(glm::vec3(0.1f));
    const PathIntegrator integrator(tracer, env, 4);
    CameraSpec spec;
    spec.to_world =
        glm::inverse(glm::lookAt(glm::vec3(0, 3, 6), glm::vec3(0, 0.8f, 0), glm::vec3(0, 1, 0)));
    RenderOptions opt;
    opt.width = 64;
    opt.height = 48;
    opt.spp = 8;
    opt.threads = 2;
    return render(Camera(spec, opt.width, opt.height), integrator, opt);
}

TEST(Instancing, RendersTheImageOfItsFlattenedScene) {
    const Scene s = instanced_scene();
    const Scene f = flattened(s);
    SceneBvh bvh({}, BvhUpdate::automatic);
    const Film a = render_path(s, bvh.update(s));
    const WideBvh flat(geometry_triangles(f));
    const Film b = render_path(f, flat);
    // The same sample sequences meet the same surfaces and choose the same lights, so only the
    // rare path that a rounding sends elsewhere may differ.
    double sum = 0.0, diff = 0.0;
    int far = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const glm::vec3 pa = a.at(x, y).rgb, pb = b.at(x, y).rgb;
            sum += double(pb.x + pb.y + pb.z);
            const float d = std::abs(pa.x - pb.x) + std::abs(pa.y - pb.y) + std::abs(pa.z - pb.z);
            diff += double(d);
            if (d > 1e-3f * (pb.x + pb.y + pb.z) + 1e-5f) ++far;
        }
    EXPECT_GT(sum, 0.05 * a.width() * a.height());  // Lit by the panels, not black.
    EXPECT_LT(diff, 1e-3 * sum);
    EXPECT_LT(far, a.width() * a.height() / 100) << far << " pixels differ";
}

TEST(Instancing, TheAcceleratorFollowsInstancesThatMove) {
    Scene s = instanced_scene();
    SceneBvh bvh({}, BvhUpdate::refit);
    const Ray down{{-1.2f, 5, 0}, {0, -1, 0}};
    const std::optional<Hit> before = bvh.update(s).intersect(down);
    ASSERT_TRUE(before);
    EXPECT_EQ(before->instance, 0u);
    EXPECT_NEAR(before->t, 4.0f, 1e-5f);
    // Instance 0 moves aside: the ray now meets the floor.
    s.instances[0].to_world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2.5f));
    const std::optional<Hit> after = bvh.update(s).intersect(down);
    ASSERT_TRUE(after);
    EXPECT_EQ(after->instance, no_instance);
    EXPECT_NEAR(after->t, 5.0f, 1e-5f);
    EXPECT_EQ(bvh.builds(), 3);  // The floor's and the two meshes', once.
    EXPECT_EQ(bvh.refits(), 3);
}

}  // namespace
}  // namespace glint
