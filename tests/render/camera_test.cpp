#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "base/error.h"

namespace glint {
namespace {

void expect_vec_near(glm::vec3 a, glm::vec3 b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(Camera, CentreOfFilmLooksDownMinusZ) {
    CameraSpec spec;
    spec.yfov = 1.0f;
    const Camera cam(spec, 200, 100);
    const Ray r = cam.generate_ray({100.0f, 50.0f});
    expect_vec_near(r.origin, {0, 0, 0});
    expect_vec_near(r.dir, {0, 0, -1});
}

TEST(Camera, YfovIsVerticalAndTheHorizontalFollowsTheAspect) {
    CameraSpec spec;
    spec.yfov = 1.0f;
    const Camera cam(spec, 200, 100);
    const float t = std::tan(0.5f);
    // Top edge centre (row 0 is the top): +Y.
    const Ray top = cam.generate_ray({100.0f, 0.0f});
    EXPECT_NEAR(top.dir.y / -top.dir.z, t, 1e-5f);
    // Right edge centre: 2x wider.
    const Ray right = cam.generate_ray({200.0f, 50.0f});
    EXPECT_NEAR(right.dir.x / -right.dir.z, 2.0f * t, 1e-5f);
    EXPECT_NEAR(glm::length(right.dir), 1.0f, 1e-6f);
}

TEST(Camera, PixelCentreConvention) {
    // A 2x2 image: pixel (0, 0)'s centre is up and to the left.
    CameraSpec spec;
    spec.yfov = 1.0f;
    const Camera cam(spec, 2, 2);
    const Ray r = cam.generate_ray({0.5f, 0.5f});
    EXPECT_LT(r.dir.x, 0.0f);
    EXPECT_GT(r.dir.y, 0.0f);
    EXPECT_NEAR(r.dir.x, -r.dir.y, 1e-6f);
}

TEST(Camera, OrthographicUsesXmagYmagAsHalfExtents) {
    CameraSpec spec;
    spec.projection = Projection::orthographic;
    spec.xmag = 3.0f;
    spec.ymag = 2.0f;
    spec.to_world = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
    const Camera cam(spec, 30, 20);
    const Ray corner = cam.generate_ray({0.0f, 0.0f});
    expect_vec_near(corner.origin, {1 - 3, 2 + 2, 3});
    expect_vec_near(corner.dir, {0, 0, -1});
    const Ray far = cam.generate_ray({30.0f, 20.0f});
    expect_vec_near(far.origin, {1 + 3, 2 - 2, 3});
}

TEST(Camera, FollowsItsTransform) {
    CameraSpec spec;
    // Rotated 90 degrees about +Y: -Z maps to -X.
    spec.to_world = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0));
    spec.to_world[3] = glm::vec4(5, 0, 0, 1);
    const Camera cam(spec, 10, 10);
    const Ray r = cam.generate_ray({5.0f, 5.0f});
    expect_vec_near(r.origin, {5, 0, 0});
    expect_vec_near(r.dir, {-1, 0, 0});
}

TEST(Camera, DefaultResolution) {
    EXPECT_EQ(default_resolution(nullptr), glm::ivec2(1280, 720));
    CameraSpec p;
    EXPECT_EQ(default_resolution(&p), glm::ivec2(1280, 720));
    p.aspect_ratio = 1.5f;
    EXPECT_EQ(default_resolution(&p), glm::ivec2(1080, 720));
    CameraSpec o;
    o.projection = Projection::orthographic;
    o.xmag = 2.0f;
    o.ymag = 1.0f;
    EXPECT_EQ(default_resolution(&o), glm::ivec2(1440, 720));
}

TEST(Camera, SelectionByIndexAndName) {
    Scene scene;
    scene.source = "s.gltf";
    scene.cameras.resize(2);
    scene.cameras[0].name = "main";
    scene.cameras[1].name = "side";
    EXPECT_EQ(&select_camera(scene, "1"), &scene.cameras[1]);
    EXPECT_EQ(&select_camera(scene, "side"), &scene.cameras[1]);
    EXPECT_EQ(&select_camera(scene, "main"), &scene.cameras[0]);
    EXPECT_THROW(select_camera(scene, "2"), Error);
    EXPECT_THROW(select_camera(scene, "top"), Error);
}

}  // namespace
}  // namespace glint
