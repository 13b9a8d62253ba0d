#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

#include "accel/bvh.h"
#include "render/bsdf.h"
#include "render/direct_integrator.h"
#include "render/path_integrator.h"
#include "scene/gltf_loader.h"

namespace glint {
namespace {

/// A two-triangle floor, a triangle above it and a point light: enough for shadows.
Scene small_scene() {
    Scene s;
    s.source = "test";
    s.positions = {{-2, 0, -2},   {2, 0, -2},   {2, 0, 2},    {-2, 0, 2},
                   {-0.5f, 1, 0}, {0.5f, 1, 0}, {0, 1, -0.7f}};
    s.normals.assign(s.positions.size(), glm::vec3(0, 1, 0));
    s.texcoords0.assign(s.positions.size(), glm::vec2(0));
    s.texcoords1 = s.texcoords0;
    s.colors.assign(s.positions.size(), glm::vec4(1));
    s.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}};
    s.triangle_materials = {0, 0, 0};
    s.materials.resize(1);
    Light l;
    l.position = {0.3f, 3, 0.2f};
    l.intensity = 10;
    s.lights = {l};
    return s;
}

Film render_with(const Scene& scene, int threads, int tile, uint64_t seed = 0) {
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Environment env(glm::vec3(0.2f));
    const DirectIntegrator integrator(tracer, env);
    CameraSpec spec;
    spec.to_world[3] = glm::vec4(0, 1.5f, 5, 1);
    RenderOptions opt;
    opt.width = 61;
    opt.height = 43;
    opt.spp = 4;
    opt.threads = threads;
    opt.tile_size = tile;
    opt.seed = seed;
    return render(Camera(spec, opt.width, opt.height), integrator, opt);
}

bool identical(const Film& a, const Film& b) {
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (std::memcmp(&a.at(x, y), &b.at(x, y), sizeof(FilmPixel)) != 0) return false;
    return true;
}

TEST(Renderer, SameBitsForAnyThreadCountAndTileSize) {
    const Scene scene = small_scene();
    const Film one = render_with(scene, 1, 32);
    EXPECT_TRUE(identical(one, render_with(scene, 2, 32)));
    EXPECT_TRUE(identical(one, render_with(scene, 5, 7)));
    EXPECT_FALSE(identical(one, render_with(scene, 2, 32, 1)));  // The seed matters.
}

TEST(Renderer, StopRequestLeavesTheFilmIncomplete) {
    const Scene scene = small_scene();
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const DirectIntegrator integrator(tracer, Environment{glm::vec3(1.0f)});
    RenderOptions opt;
    opt.width = 64;
    opt.height = 64;
    opt.spp = 1;
    std::stop_source stop;
    int tiles = 0;
    RenderStats stats;
    // Stop after the first finished tile; the rest of the image stays black.
    const Film film = render(
        Camera(CameraSpec{}, 64, 64), integrator, opt, &stats,
        [&](double) {
            if (++tiles == 1) stop.request_stop();
        },
        stop.get_token());
    EXPECT_FALSE(stats.complete);
    EXPECT_LT(stats.samples, uint64_t(64 * 64));
    EXPECT_EQ(film.at(63, 63).rgb, glm::vec3(0.0f));

    RenderStats full;
    render(Camera(CameraSpec{}, 64, 64), integrator, opt, &full);
    EXPECT_TRUE(full.complete);
    EXPECT_EQ(full.samples, uint64_t(64 * 64));
}

TEST(Tracer, CameraRaysPassTheBackOfSingleSidedFacesOnly) {
    Scene scene = small_scene();
    const Bvh bvh(geometry_triangles(scene));
    // The floor faces +Y; from below, a camera ray sees its back.
    const Ray from_below{{1.5f, -1, 1.5f}, {0, 1, 0}};
    {
        const Tracer tracer(scene, bvh);
        EXPECT_FALSE(tracer.closest(from_below, true));  // Culled: single-sided by default.
        EXPECT_TRUE(tracer.closest(from_below, false));  // Still blocks light.
        EXPECT_TRUE(tracer.occluded(from_below));
    }
    scene.materials[0].double_sided = true;
    const Tracer tracer(scene, bvh);
    EXPECT_TRUE(tracer.closest(from_below, true));
}

TEST(Tracer, CameraRaysSeeTheBackOfBlendedFaces) {
    // A blended shell shows its far wall through its near one, single-sided or not; the floor's
    // alpha is 1, so the blend never lets this ray through.
    Scene scene = small_scene();
    scene.materials[0].alpha_mode = AlphaMode::blend;
    ASSERT_FALSE(scene.materials[0].double_sided);
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    Rng rng(1, 0, 0, 0);
    EXPECT_TRUE(tracer.closest(Ray{{1.5f, -1, 1.5f}, {0, 1, 0}}, true, &rng));
}

/// An accelerator that reports each hit's t an ulp short, as Embree can (its t is a reciprocal
/// times a distance), so that a hit at t_min comes back before it. Counts its queries, and
/// gives up after `limit`.
class ShortHitAccelerator final : public Accelerator {
  public:
    explicit ShortHitAccelerator(const Accelerator& inner) : inner_(inner) {}
    std::optional<Hit> intersect(const Ray& ray) const override {
        if (++queries > limit) return std::nullopt;
        std::optional<Hit> hit = inner_.intersect(ray);
        if (hit) hit->t = std::nextafter(hit->t, 0.0f);
        return hit;
    }
    bool occluded(const Ray& ray) const override { return intersect(ray).has_value(); }
    std::size_t memory_bytes() const override { return 0; }
    static constexpr int limit = 1000;
    mutable int queries = 0;

  private:
    const Accelerator& inner_;
};

TEST(Tracer, PassingMaskedHitsAlwaysMovesTheRayOn) {
    Scene scene = small_scene();
    scene.materials[0].alpha_mode = AlphaMode::mask;
    scene.materials[0].base_color_factor.a = 0.0f;  // Everything is cut away.
    const Bvh bvh(geometry_triangles(scene));
    const ShortHitAccelerator accel(bvh);
    const Tracer tracer(scene, accel);
    // Through the small triangle (t = 2), then the floor (t = 3). Each is found twice: first
    // from before it, then from t_min = its reported t + 1 ulp = its true t, after which t_min
    // moves past it. Moving on from the reported t instead would find it again forever.
    const Ray down{{0.1f, 3, -0.1f}, {0, -1, 0}};
    EXPECT_FALSE(tracer.closest(down).has_value());
    EXPECT_EQ(accel.queries, 5);
}

TEST(Integrators, UnlitMaterialsShowTheirBaseColour) {
    Scene scene = small_scene();
    scene.materials[0].unlit = true;
    scene.materials[0].base_color_factor = {0.25f, 0.5f, 0.75f, 1.0f};
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Environment env{glm::vec3(3.0f)};
    const DirectIntegrator direct(tracer, env);
    const PathIntegrator path(tracer, env, PathOptions{8, false, {}});
    const Ray down{{1.5f, 5, 1.5f}, {0, -1, 0}};
    for (const Integrator* integrator :
         {static_cast<const Integrator*>(&direct), static_cast<const Integrator*>(&path)}) {
        Sampler sampler(0, 0, 0, 0);
        const SampleResult r = integrator->li(down, sampler);
        EXPECT_EQ(r.radiance, glm::vec3(0.25f, 0.5f, 0.75f));
    }
}

TEST(DirectIntegrator, PointLightAndItsShadow) {
    const Scene scene = small_scene();
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const Environment black;
    const DirectIntegrator integrator(tracer, black);
    Sampler sampler(0, 0, 0, 0);

    // Lit floor point: L = f(wo, wi) cos(theta) I / d^2, with glTF's default material (white,
    // metallic 1, roughness 1) seen from straight above.
    const glm::vec3 p{1.5f, 0, 1.5f};
    const glm::vec3 to_light = scene.lights[0].position - p;
    const float d2 = glm::dot(to_light, to_light);
    ShadingParams white_metal;
    const glm::vec3 up(0, 1, 0);
    const float expected = Bsdf(white_metal, up, up).eval(glm::normalize(to_light)).r * 10.0f / d2;
    EXPECT_GT(expected, 0.05f);
    const SampleResult lit = integrator.li(Ray{p + glm::vec3(0, 5, 0), {0, -1, 0}}, sampler);
    ASSERT_TRUE(lit.hit);
    EXPECT_NEAR(lit.radiance.r, expected, 1e-5f);
    EXPECT_NEAR(lit.depth, 5.0f, 1e-5f);
    EXPECT_NEAR(lit.normal.y, 1.0f, 1e-6f);

    // The occluder's shadow: the light through the occluder's centroid meets the floor here.
    const glm::vec3 centroid{0, 1, -0.7f / 3};
    const glm::vec3 dir = centroid - scene.lights[0].position;
    const glm::vec3 shadow = scene.lights[0].position + dir * (scene.lights[0].position.y / -dir.y);
    const SampleResult dark =
        integrator.li(Ray{shadow + glm::vec3(0.0f, 0.5f, 0.0f), {0, -1, 0}}, sampler);
    ASSERT_TRUE(dark.hit);
    EXPECT_EQ(dark.radiance, glm::vec3(0.0f));

    // A miss sees the environment, with infinite depth.
    const SampleResult miss = integrator.li(Ray{{0, 5, 0}, {0, 1, 0}}, sampler);
    EXPECT_FALSE(miss.hit);
    EXPECT_TRUE(std::isinf(miss.depth));
}

}  // namespace
}  // namespace glint
