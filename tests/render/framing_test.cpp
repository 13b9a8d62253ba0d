// Automatic framing, --fit and turntable orbits: the projected triangles fill 90 % of the
// frame's limiting dimension (within 2 %, the tolerance; the construction is exact up to
// rounding), centred, for boxes and spheres of known size, perspective and orthographic.

#include "render/framing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/sampling.h"

namespace glint {
namespace {

Scene mesh_scene(std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles) {
    Scene s;
    s.source = "test";
    s.positions = std::move(positions);
    s.triangles = std::move(triangles);
    for (const glm::uvec3& t : s.triangles)
        for (unsigned i : {t.x, t.y, t.z}) s.bounds.extend(s.positions[i]);
    return s;
}

/// An axis-aligned box from lo to hi, as 12 triangles.
Scene box_scene(glm::vec3 lo, glm::vec3 hi) {
    std::vector<glm::vec3> p;
    for (int i = 0; i < 8; ++i)
        p.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
    return mesh_scene(p, {{0, 1, 3},
                          {0, 3, 2},
                          {4, 6, 7},
                          {4, 7, 5},
                          {0, 4, 5},
                          {0, 5, 1},
                          {2, 3, 7},
                          {2, 7, 6},
                          {0, 2, 6},
                          {0, 6, 4},
                          {1, 5, 7},
                          {1, 7, 3}});
}

/// A UV sphere of radius r about c (64 x 32 quads), plus one unused far-away vertex that
/// framing must ignore.
Scene sphere_scene(glm::vec3 c, float r) {
    std::vector<glm::vec3> p;
    std::vector<glm::uvec3> t;
    const int nu = 64, nv = 32;
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            const float theta = pi * float(j) / nv, phi = 2 * pi * float(i) / nu;
            p.push_back(c + r * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                          std::sin(theta) * std::sin(phi)));
        }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const unsigned a = unsigned(j * (nu + 1) + i), b = a + 1, d = a + nu + 1, e = d + 1;
            t.push_back({a, d, b});
            t.push_back({b, d, e});
        }
    p.push_back({1e6f, 1e6f, 1e6f});
    return mesh_scene(p, t);
}

/// The triangles' extent on the film: min and max of x and y over the vertices, in units of the
/// frame's half size (so the frame is [-1, 1]^2).
struct Extent {
    glm::vec2 lo{1e30f}, hi{-1e30f};
};

Extent film_extent(const CameraSpec& cam, const Scene& s, float aspect) {
    const glm::vec3 eye(cam.to_world[3]);
    const glm::vec3 right = glm::normalize(glm::vec3(cam.to_world[0]));
    const glm::vec3 up = glm::normalize(glm::vec3(cam.to_world[1]));
    const glm::vec3 fwd = -glm::normalize(glm::vec3(cam.to_world[2]));
    Extent e;
    for (const glm::uvec3& t : s.triangles)
        for (unsigned i : {t.x, t.y, t.z}) {
            const glm::vec3 d = s.positions[i] - eye;
            glm::vec2 f;
            if (cam.projection == Projection::perspective) {
                const float z = glm::dot(d, fwd);
                EXPECT_GT(z, 0.0f) << "a vertex behind the camera";
                const float ty = std::tan(0.5f * cam.yfov);
                f = {glm::dot(d, right) / z / (ty * aspect), glm::dot(d, up) / z / ty};
            } else {
                EXPECT_GT(glm::dot(d, fwd), 0.0f) << "a vertex behind the camera plane";
                f = {glm::dot(d, right) / cam.xmag, glm::dot(d, up) / cam.ymag};
            }
            e.lo = glm::min(e.lo, f);
            e.hi = glm::max(e.hi, f);
        }
    return e;
}

/// The limiting dimension spans 90 % of the frame, centred; the other fits inside.
void expect_framed(const Extent& e) {
    const glm::vec2 span = e.hi - e.lo;
    const int limit = span.x >= span.y ? 0 : 1;
    EXPECT_NEAR(span[limit], 1.8f, 0.018f) << "limiting dimension " << limit;
    EXPECT_NEAR(e.hi[limit] + e.lo[limit], 0.0f, 0.01f) << "not centred";
    EXPECT_LE(span[1 - limit], 1.8f + 1e-4f);
    EXPECT_GE(e.lo[1 - limit], -1.0f);
    EXPECT_LE(e.hi[1 - limit], 1.0f);
}

TEST(Framing, BoxesFillNinetyPercentOfTheLimitingDimension) {
    for (float aspect : {16.0f / 9.0f, 1.0f, 0.5f}) {
        for (const Scene& s : {box_scene({-10, 0, -3}, {30, 5, 2}), box_scene({0, 0, 0}, {1, 8, 1}),
                               box_scene({-1e-3f, -1e-3f, -1e-3f}, {1e-3f, 1e-3f, 1e-3f})}) {
            SCOPED_TRACE(aspect);
            const CameraSpec cam = framing_camera(s, {aspect});
            expect_framed(film_extent(cam, s, aspect));
        }
    }
}

TEST(Framing, SpheresFillNinetyPercentAndUnusedVerticesDoNotCount) {
    const Scene s = sphere_scene({3, -2, 5}, 2.5f);
    const CameraSpec cam = framing_camera(s, {16.0f / 9.0f});
    const Extent e = film_extent(cam, s, 16.0f / 9.0f);
    expect_framed(e);
    EXPECT_NEAR(e.hi.y - e.lo.y, 1.8f, 0.018f);  // A sphere in a wide frame: height limits.
}

TEST(Framing, FitKeepsTheCamerasDirectionAndProjection) {
    const Scene s = box_scene({-1, -1, -1}, {2, 3, 1});
    CameraSpec cam;
    cam.yfov = 0.5f;
    cam.to_world = glm::rotate(glm::mat4(1.0f), 1.0f, glm::normalize(glm::vec3(1, 2, 0.5f)));
    cam.to_world[3] = glm::vec4(100, 50, -20, 1);
    const CameraSpec fitted = fit_camera(cam, s, {1.5f});
    for (int c = 0; c < 3; ++c) EXPECT_EQ(fitted.to_world[c], cam.to_world[c]);
    EXPECT_EQ(fitted.yfov, cam.yfov);
    expect_framed(film_extent(fitted, s, 1.5f));

    CameraSpec ortho = cam;
    ortho.projection = Projection::orthographic;
    const CameraSpec fitted_ortho = fit_camera(ortho, s, {1.5f});
    EXPECT_FLOAT_EQ(fitted_ortho.xmag / fitted_ortho.ymag, 1.5f);
    expect_framed(film_extent(fitted_ortho, s, 1.5f));
}

// An animation's poses, fitted together: a box that moves from one place to another and grows
// is framed as the union of its poses would be (the frame's limit filled 90 %, centred), every
// pose stays in frame, and the same poses in the same order give the same camera, bit for bit.
TEST(Framing, PoseFitFramesEveryPoseAsTheirUnionWouldBe) {
    const std::vector<Scene> poses = {box_scene({-1, 0, -1}, {1, 1, 1}),
                                      box_scene({2, 0, -1}, {4, 2, 1}),
                                      box_scene({0, -1, -2}, {1, 0, 0})};
    for (const Projection projection : {Projection::perspective, Projection::orthographic}) {
        SCOPED_TRACE(int(projection));
        CameraSpec start = automatic_camera();
        start.projection = projection;
        const float aspect = 1.5f;
        PoseFit fit(start, {aspect});
        for (const Scene& pose : poses) fit.add(pose);
        const CameraSpec cam = fit.camera();
        for (int c = 0; c < 3; ++c) EXPECT_EQ(cam.to_world[c], start.to_world[c]);
        Scene all;  // The union, as one scene.
        for (const Scene& pose : poses) {
            const unsigned base = unsigned(all.positions.size());
            all.positions.insert(all.positions.end(), pose.positions.begin(), pose.positions.end());
            for (glm::uvec3 t : pose.triangles) all.triangles.push_back(t + base);
            all.bounds.extend(pose.bounds);
        }
        expect_framed(film_extent(cam, all, aspect));
        for (const Scene& pose : poses) {
            const Extent e = film_extent(cam, pose, aspect);
            EXPECT_GE(e.lo.x, -1.0f);
            EXPECT_LE(e.hi.x, 1.0f);
            EXPECT_GE(e.lo.y, -1.0f);
            EXPECT_LE(e.hi.y, 1.0f);
        }
        PoseFit again(start, {aspect});
        for (const Scene& pose : poses) again.add(pose);
        EXPECT_EQ(again.camera().to_world, cam.to_world);
        EXPECT_EQ(again.camera().ymag, cam.ymag);
        // One pose alone is fit_camera's fit.
        PoseFit one(start, {aspect});
        one.add(poses[1]);
        EXPECT_EQ(one.camera().to_world, fit_camera(start, poses[1], {aspect}).to_world);
    }
}

TEST(Framing, AnEmptySceneKeepsTheCamera) {
    const Scene s;
    CameraSpec cam;
    cam.to_world[3] = glm::vec4(1, 2, 3, 1);
    EXPECT_EQ(fit_camera(cam, s, {}).to_world, cam.to_world);
    EXPECT_TRUE(std::isfinite(framing_camera(s, {}).to_world[3].z));
}

TEST(Framing, TurntableFramesOrbitTheCentreAndAllStayInFrame) {
    const Scene s = box_scene({-4, 0, -1}, {4, 2, 1});  // Long in x: its width changes per view.
    const int n = 8;
    std::vector<float> turns;
    for (int k = 0; k < n; ++k) turns.push_back(2 * pi * float(k) / n);
    const float aspect = 1.0f;
    const CameraSpec base = framing_camera(s, {aspect, 0.9f, turns});
    const glm::vec3 pivot = s.bounds.centre();
    const glm::vec3 eye0(base.to_world[3]);
    float widest = 0.0f;
    for (int k = 0; k < n; ++k) {
        SCOPED_TRACE(k);
        const CameraSpec cam = orbit_camera(base, s, turns[k]);
        const glm::vec3 eye(cam.to_world[3]);
        // On the same circle about the vertical axis through the centre, 360 / n degrees apart.
        EXPECT_NEAR(eye.y, eye0.y, 1e-4f);
        const glm::vec2 r0(eye0.x - pivot.x, eye0.z - pivot.z), r(eye.x - pivot.x, eye.z - pivot.z);
        EXPECT_NEAR(glm::length(r), glm::length(r0), 1e-3f);
        const float turned = std::atan2(r0.x * r.y - r0.y * r.x, glm::dot(r0, r));
        EXPECT_NEAR(std::remainder(turned + turns[k], 2 * pi), 0.0f, 1e-4f)
            << "turned " << turned;  // Right-handed about +Y: +x turns towards -z.
        const Extent e = film_extent(cam, s, aspect);
        EXPECT_GE(e.lo.x, -0.9f - 1e-3f);
        EXPECT_LE(e.hi.x, 0.9f + 1e-3f);
        EXPECT_GE(e.lo.y, -0.9f - 1e-3f);
        EXPECT_LE(e.hi.y, 0.9f + 1e-3f);
        widest = std::max(widest, std::max(e.hi.x - e.lo.x, e.hi.y - e.lo.y));
    }
    EXPECT_GT(widest, 1.5f);  // The widest view is close to filling the frame.
}

}  // namespace
}  // namespace glint
