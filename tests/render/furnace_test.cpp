// White furnace tests: a closed white object under a uniform white sky must look exactly as
// bright as the sky wherever the BSDF conserves energy, so any light the integrator or the BSDF
// loses or invents shows up as a deviation from 1.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>
#include <vector>

#include "accel/bvh.h"
#include "render/path_integrator.h"
#include "render/renderer.h"
#include "render/tracer.h"
#include "scene_test_helpers.h"

namespace glint {
namespace {

/// Finely tessellated, smooth-shaded concentric spheres at the origin, one material each.
Scene spheres(const std::vector<std::pair<float, Material>>& shells) {
    Scene s;
    s.source = "furnace sphere";
    constexpr int rings = 96, segments = 192;
    for (std::size_t k = 0; k < shells.size(); ++k) {
        const uint32_t first = uint32_t(s.positions.size());
        for (int i = 0; i <= rings; ++i)
            for (int j = 0; j <= segments; ++j) {
                const float theta = float(M_PI) * float(i) / rings;
                const float phi = 2.0f * float(M_PI) * float(j) / segments;
                const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                                  std::sin(theta) * std::sin(phi));
                s.positions.push_back(shells[k].first * n);
                s.normals.push_back(n);
            }
        for (int i = 0; i < rings; ++i)
            for (int j = 0; j < segments; ++j) {
                const uint32_t a = first + uint32_t(i * (segments + 1) + j), b = a + segments + 1;
                // Counter-clockwise seen from outside.
                s.triangles.push_back({a, a + 1, b});
                s.triangles.push_back({a + 1, b + 1, b});
                s.triangle_materials.push_back(uint32_t(k));
                s.triangle_materials.push_back(uint32_t(k));
            }
        s.materials.push_back(shells[k].second);
    }
    finish_test_scene(s);
    return s;
}

/// A unit sphere of one material.
Scene sphere(const Material& material) {
    return spheres({{1.0f, material}});
}

/// Renders the unit sphere filling a square orthographic view, every pixel on it (through any
/// larger shells).
/// A white sky that is a map, not a constant: the path tracer samples it as a light (a
/// constant it finds by BSDF sampling alone).
Environment white_map() {
    RgbaImage image;
    image.width = 8;
    image.height = 4;
    image.pixels.assign(32, glm::vec4(1.0f));
    return Environment::equirect(image);
}

/// Path traces `scene` under `sky`, seen by `camera` on size x size pixels.
Film path_trace(const Scene& scene, const CameraSpec& camera, int spp, int size, uint64_t seed,
                const Environment& sky) {
    const Bvh bvh(geometry_triangles(scene));
    const Tracer tracer(scene, bvh);
    const PathIntegrator integrator(tracer, sky, PathOptions{64, false, {}});
    RenderOptions options;
    options.width = options.height = size;
    options.spp = spp;
    options.seed = seed;
    return render(Camera(camera, size, size), integrator, options);
}

Film furnace(const Scene& scene, int spp, int size = 16, uint64_t seed = 0,
             const Environment& sky = Environment{glm::vec3(1.0f)}) {
    CameraSpec spec;
    spec.projection = Projection::orthographic;
    spec.xmag = spec.ymag = 0.65f;  // Inside the silhouette: every ray hits.
    spec.to_world[3] = glm::vec4(0, 0, 5, 1);
    return path_trace(scene, spec, spp, size, seed, sky);
}

Film furnace(const Material& material, int spp, int size = 16, uint64_t seed = 0,
             const Environment& sky = Environment{glm::vec3(1.0f)}) {
    return furnace(sphere(material), spp, size, seed, sky);
}

struct Stats {
    double mean = 0, min = 1e9, max = -1e9, rms_error = 0;  // Of the green channel, against 1.
    double stddev = 0;                                      // Of the green channel, per pixel.
};

Stats stats(const Film& film) {
    Stats s;
    const double n = double(film.width()) * film.height();
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const double v = film.at(x, y).rgb.g;
            s.mean += v / n;
            s.min = std::min(s.min, v);
            s.max = std::max(s.max, v);
            s.rms_error += (v - 1.0) * (v - 1.0) / n;
        }
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const double d = film.at(x, y).rgb.g - s.mean;
            s.stddev += d * d / (n - 1.0);
        }
    s.rms_error = std::sqrt(s.rms_error);
    s.stddev = std::sqrt(s.stddev);
    return s;
}

Material white(float metallic, float roughness, float specular = 1.0f) {
    Material m;
    m.metallic_factor = metallic;
    m.roughness_factor = roughness;
    m.specular_factor = specular;
    return m;
}

TEST(Furnace, WhiteLambertianSphereIsAsBrightAsTheSky) {
    const Stats s = stats(furnace(white(0.0f, 1.0f, 0.0f), 64));
    std::printf("white Lambertian: mean %.4f, min %.4f\n", s.mean, s.min);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
    EXPECT_GT(s.min, 0.85);  // No black speckles.
}

TEST(Furnace, WhiteMirrorReflectsTheSkyExactly) {
    const Film film = furnace(white(1.0f, 0.0f), 4);
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x)
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(film.at(x, y).rgb[c], 1.0f, 1e-5f);
}

TEST(Furnace, RoughWhiteMetalKeepsItsEnergy) {
    // Single-scattering GGX would lose up to ~40% at roughness 1; with multiple scattering, not.
    for (float roughness : {0.3f, 0.6f, 1.0f}) {
        const Stats s = stats(furnace(white(1.0f, roughness), 64));
        RecordProperty("mean_roughness_" + std::to_string(roughness), std::to_string(s.mean));
        std::printf("rough white metal, roughness %.1f: mean %.4f, min %.4f\n", roughness, s.mean,
                    s.min);
        EXPECT_NEAR(s.mean, 1.0, 0.02) << "roughness " << roughness;
    }
}

TEST(Furnace, RoughWhiteMetalIsNotNoisy) {
    // At roughness 1 about half of the visible-normal reflections point below the surface; a
    // BSDF that makes up for them by scaling the survivors (Turquin's compensation) leaves each
    // pixel of this furnace at 16 spp with a standard deviation of 0.198 (values 0.36 to 1.63).
    // Sampling the lost energy as its own cosine-weighted lobe (Kulla and Conty's) gives 0.125.
    const Stats s = stats(furnace(white(1.0f, 1.0f), 16, 32, 3));
    RecordProperty("stddev_16spp", std::to_string(s.stddev));
    std::printf("rough white metal at 16 spp: mean %.4f, stddev %.4f, range %.3f..%.3f\n", s.mean,
                s.stddev, s.min, s.max);
    EXPECT_NEAR(s.mean, 1.0, 0.02);
    EXPECT_LT(s.stddev, 0.16);
}

TEST(Furnace, ErrorFallsAtLeastAsOneOverTheSquareRootOfTheSampleCount) {
    // Quadrupling the samples must at least halve (within 10 %) a pixel's RMS distance from the
    // converged image, the same renderer's at 2048 spp with another seed, as a Monte Carlo
    // estimator's error does (one that stops improving is not converging); the stratified first
    // bounces (render/sampler.h) let it fall faster. The distance from the exact 1 would stop
    // at the albedo tables' bias of about 0.3 %, which the tests above bound.
    const Material m = white(0.0f, 0.5f, 1.0f);
    const int size = 32;
    const Film converged = furnace(m, 2048, size, 77);
    double last = 0;
    for (int spp : {4, 16, 64}) {
        const Film film = furnace(m, spp, size, 5);
        double sum = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const double d = film.at(x, y).rgb.g - converged.at(x, y).rgb.g;
                sum += d * d;
            }
        const double e = std::sqrt(sum / (size * size));
        std::printf("%d spp: RMS error %.5f\n", spp, e);
        if (last > 0) {
            EXPECT_GT(last / e, 1.8) << spp << " spp";
        }
        last = e;
    }
}

Material glass(float roughness, float ior) {
    Material m;
    m.metallic_factor = 0.0f;
    m.roughness_factor = roughness;
    m.transmission_factor = 1.0f;
    m.thickness_factor = 1.0f;  // A volume: rays refract into the sphere and out again.
    m.ior = ior;
    return m;
}

TEST(Furnace, SmoothGlassSphereIsAsBrightAsTheSky) {
    // Reflection and refraction split the light by the exact Fresnel term at every crossing;
    // inside, total internal reflection keeps what cannot leave. Nothing is absorbed, so every
    // pixel converges to the sky's 1, whatever the path (the eta^2 of entering and of leaving
    // cancel).
    const Stats s = stats(furnace(glass(0.0f, 1.5f), 64));
    std::printf("smooth glass: mean %.4f, min %.4f, max %.4f\n", s.mean, s.min, s.max);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
    EXPECT_GT(s.min, 0.8);
    EXPECT_LT(s.max, 1.2);
}

TEST(Furnace, RussianRouletteLeavesPathsThroughGlassAlone) {
    // Across lossless smooth glass a path keeps all its light (the eta^2 of entering and of
    // leaving cancel), however often it reflects inside: roulette there could only add noise,
    // so it waits for bounces that scatter. Every pixel is then 1 at a single sample.
    const Stats s = stats(furnace(glass(0.0f, 1.5f), 1, 24));
    EXPECT_NEAR(s.min, 1.0, 1e-4);
    EXPECT_NEAR(s.max, 1.0, 1e-4);
}

// Inside a closed grey sphere that glows, radiance is the same everywhere and in every
// direction: L = Le + albedo L, so Le / (1 - albedo). At albedo 0.5 an eighth of it comes after
// the third bounce, where Russian roulette ends most paths: dividing a survivor's throughput by
// anything but its survival probability, or judging with another number than the one it divides
// by, moves the mean off 1 by several percent.
TEST(Furnace, InsideAGlowingGreySphereRadianceIsEmissionOverOneMinusAlbedo) {
    Material grey = white(0.0f, 1.0f, 0.0f);
    grey.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    grey.emissive_factor = glm::vec3(0.5f);
    grey.double_sided = true;  // Seen from inside: its back faces.
    const CameraSpec centre;   // Looking down -z.
    const Stats s = stats(path_trace(sphere(grey), centre, 64, 16, 0, Environment{}));
    std::printf("inside a glowing grey sphere: mean %.4f, per-pixel stddev %.4f\n", s.mean,
                s.stddev);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
}

TEST(Furnace, DispersiveGlassSphereHasNoColourCast) {
    // Each path through the glass follows one wavelength and carries its colour; in the white
    // furnace their mean is white in every channel. Dispersion 0 is no dispersion, bit for bit.
    Material m = glass(0.0f, 1.5f);
    m.dispersion = 1.0f;
    const Film film = furnace(m, 256, 12);
    glm::dvec3 mean(0.0);
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x)
            mean += glm::dvec3(film.at(x, y).rgb) / double(film.width() * film.height());
    std::printf("dispersive glass: mean %.4f %.4f %.4f\n", mean.r, mean.g, mean.b);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], 1.0, 0.03) << "channel " << k;
    m.dispersion = 0.0f;
    const Film none = furnace(m, 4), plain = furnace(glass(0.0f, 1.5f), 4);
    for (int y = 0; y < none.height(); ++y)
        for (int x = 0; x < none.width(); ++x) ASSERT_EQ(none.at(x, y).rgb, plain.at(x, y).rgb);
}

TEST(Furnace, RoughGlassSphereKeepsItsEnergy) {
    // Single-scattering rough glass would lose light at each of its many crossings; the
    // compensated interface does not.
    for (float roughness : {0.5f, 1.0f}) {
        const Stats s = stats(furnace(glass(roughness, 1.5f), 64));
        std::printf("rough glass, roughness %.1f: mean %.4f, min %.4f, max %.4f\n", roughness,
                    s.mean, s.min, s.max);
        EXPECT_NEAR(s.mean, 1.0, 0.03) << "roughness " << roughness;
    }
}

TEST(Furnace, ThinGlassShellLetsLightSamplingThroughWithoutCountingItTwice) {
    // A white Lambertian sphere inside a smooth thin glass shell, which reflects F and passes
    // the rest straight on: nothing is lost, so the furnace stays at 1. Shadow rays from the
    // inner sphere see the sky through the shell, and BSDF samples through it must be weighted
    // against them as if the shell were not there; counting both fully would pass 1, ignoring
    // the shadow rays' share would fall below it.
    Material shell;
    shell.metallic_factor = 0.0f;
    shell.roughness_factor = 0.0f;
    shell.transmission_factor = 1.0f;
    shell.double_sided = true;
    // The sky is a map, so that it is light-sampled (a constant one is not).
    const Stats s = stats(
        furnace(spheres({{1.0f, white(0.0f, 1.0f, 0.0f)}, {1.4f, shell}}), 64, 16, 0, white_map()));
    std::printf("Lambertian sphere in a thin glass shell: mean %.4f, min %.4f, stddev %.4f\n",
                s.mean, s.min, s.stddev);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
    EXPECT_GT(s.min, 0.85);  // Lit by shadow rays through the shell, not by rare BSDF samples.
}

TEST(Furnace, UniformSkyIsFoundByBsdfSamplingAlone) {
    // A constant sky is not sampled as a light: a white Lambertian sphere's every cosine-sampled
    // direction escapes with weight exactly its albedo, so each pixel is 1 at one sample. Under
    // the same sky as a light-sampled map, MIS between the two spreads the pixels.
    const Material m = white(0.0f, 1.0f, 0.0f);
    const Stats uniform = stats(furnace(m, 1));
    EXPECT_NEAR(uniform.min, 1.0, 1e-5);
    EXPECT_NEAR(uniform.max, 1.0, 1e-5);
    const Stats map = stats(furnace(m, 1, 16, 0, white_map()));
    EXPECT_NEAR(map.mean, 1.0, 0.1);
    EXPECT_GT(map.stddev, 0.01);
}

/// Counts the rays an integrator traces by whether they skip the triangle they leave.
class CountingAccelerator final : public Accelerator {
  public:
    explicit CountingAccelerator(const Accelerator& inner, uint32_t triangles)
        : inner_(inner), triangles_(triangles) {}
    std::optional<Hit> intersect(const Ray& ray) const override {
        count(ray);
        return inner_.intersect(ray);
    }
    bool occluded(const Ray& ray) const override {
        count(ray);
        return inner_.occluded(ray);
    }
    std::size_t memory_bytes() const override { return inner_.memory_bytes(); }

    mutable std::atomic<int> from_nowhere{0}, leaving{0}, bad{0};

  private:
    void count(const Ray& ray) const {
        if (ray.skip_prim == no_prim) {
            ++from_nowhere;
        } else {
            ++leaving;
            if (ray.skip_prim >= triangles_ || ray.skip_instance != no_instance) ++bad;
        }
    }
    const Accelerator& inner_;
    uint32_t triangles_;
};

TEST(Furnace, EveryRayButTheCameraRaysSkipsTheTriangleItLeaves) {
    // Through glass and off a diffuse core, under a light-sampled sky: bounce rays, shadow rays
    // and rays on through the glass all start on a surface.
    const Scene scene = spheres({{1.0f, glass(0.0f, 1.5f)}, {0.5f, white(0.0f, 1.0f, 0.0f)}});
    const Bvh bvh(geometry_triangles(scene));
    const CountingAccelerator counting(bvh, uint32_t(scene.triangles.size()));
    const Tracer tracer(scene, counting);
    const Environment sky = white_map();
    const PathIntegrator integrator(tracer, sky, PathOptions{8, false, {}});
    CameraSpec spec;
    spec.projection = Projection::orthographic;
    spec.xmag = spec.ymag = 0.65f;
    spec.to_world[3] = glm::vec4(0, 0, 5, 1);
    RenderOptions options;
    options.width = options.height = 8;
    options.spp = 2;
    render(Camera(spec, 8, 8), integrator, options);
    // The camera's: one per sample, and one per pixel through its centre for the AOVs.
    EXPECT_EQ(counting.from_nowhere.load(), 8 * 8 * (2 + 1));
    EXPECT_GT(counting.leaving.load(), 8 * 8 * 2 * 3);
    EXPECT_EQ(counting.bad.load(), 0);
}

TEST(Furnace, TranslucentWhiteSphereIsAsBrightAsTheSky) {
    // Half the Lambertian lobe through the thin wall to the inside and out again: lossless.
    Material m = white(0.0f, 1.0f, 0.0f);
    m.diffuse_transmission_factor = 0.5f;
    const Stats s = stats(furnace(m, 64));
    std::printf("translucent white sphere: mean %.4f, min %.4f\n", s.mean, s.min);
    EXPECT_NEAR(s.mean, 1.0, 0.01);
}

TEST(Furnace, AbsorbingVolumeFollowsBeerLambert) {
    // An index-matched (ior 1) smooth volume neither reflects nor bends light, so each camera
    // ray crosses the sphere along its chord, 2 sqrt(1 - r^2), and comes out darkened by
    // exp(-sigma chord) per channel, sigma = -ln(attenuationColor) / attenuationDistance.
    Material m = glass(0.0f, 1.0f);
    m.attenuation_color = {0.5f, 0.8f, 1.0f};
    m.attenuation_distance = 1.5f;
    const int size = 16;
    const Film film = furnace(m, 1, size);
    const float pixel = 2.0f * 0.65f / float(size);
    for (int y = 0; y < size; y += 3)
        for (int x = 0; x < size; x += 3) {
            // The pixel's one sample, where the renderer puts it (seed 0).
            const glm::vec2 at = Sampler(0, uint32_t(x), uint32_t(y), 0).pixel_2d();
            const float px = (float(x) + at.x) * pixel - 0.65f,
                        py = 0.65f - (float(y) + at.y) * pixel;
            const float chord = 2.0f * std::sqrt(1.0f - px * px - py * py);
            for (int c = 0; c < 3; ++c) {
                const float expected = std::exp(std::log(m.attenuation_color[c]) * chord / 1.5f);
                // The tessellated sphere's chords are a little shorter than the round one's.
                EXPECT_NEAR(film.at(x, y).rgb[c], expected, 1e-3f * expected)
                    << x << "," << y << " channel " << c;
            }
        }
}

}  // namespace
}  // namespace glint
