#pragma once

// Shared by the glTF loader tests (tests/scene/gltf_*_test.cpp, one per file of src/scene/gltf_*):
// the fixtures of tests/data/gltf/ (regenerate them with tests/data/make_fixtures.py), tolerant
// comparisons, and the checks of loaded scenes, failures and warnings they all make.

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <glm/geometric.hpp>
#include <ostream>
#include <string>

#include "base/error.h"
#include "scene/gltf_loader.h"

namespace glm {
// Lets GoogleTest print triangles in failure messages.
inline void PrintTo(const uvec3& v, std::ostream* os) {
    *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
}  // namespace glm

namespace glint {

inline constexpr float eps = 1e-6f;

inline std::filesystem::path fixture(const std::string& name) {
    return std::filesystem::path(GLINT_SOURCE_DIR) / "tests" / "data" / "gltf" / name;
}

/// The options that choose glTF scene `index`.
inline LoadOptions scene_index(int index) {
    LoadOptions options;
    options.scene = index;
    return options;
}

inline Scene load(const std::string& name, const LoadOptions& options = {}) {
    return load_gltf(fixture(name), options);
}

/// Component-wise |a - b| <= tol for glm vectors, with both printed on failure.
template <int N>
::testing::AssertionResult near(const glm::vec<N, float>& actual,
                                const glm::vec<N, float>& expected, float tol = eps) {
    bool ok = true;
    for (int i = 0; i < N; ++i) ok = ok && std::abs(actual[i] - expected[i]) <= tol;
    if (ok) return ::testing::AssertionSuccess();
    auto str = [](const glm::vec<N, float>& v) {
        std::string s = "(";
        for (int i = 0; i < N; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
        return s + ")";
    };
    return ::testing::AssertionFailure() << "actual " << str(actual) << " vs expected "
                                         << str(expected) << " (tol " << tol << ")";
}

/// The same triangle with the same winding: equal up to a cyclic rotation of its corners.
inline bool same_cycle(const glm::uvec3& a, const glm::uvec3& b) {
    return a == b || a == glm::uvec3(b.y, b.z, b.x) || a == glm::uvec3(b.z, b.x, b.y);
}

/// The unit geometric normal cross(p1 - p0, p2 - p0) of triangle i.
inline glm::vec3 geometric_normal(const Scene& s, std::size_t i) {
    const Triangle t = s.triangle(i);
    return glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
}

inline bool contains(const std::string& haystack, const std::string& needle) {
    return haystack.find(needle) != std::string::npos;
}

/// Loading `name` must throw glint::Error naming the file and saying `phrase`.
inline void expect_load_error(const std::string& name, const std::string& phrase,
                              const LoadOptions& options = {}) {
    SCOPED_TRACE(name);
    try {
        load(name, options);
        ADD_FAILURE() << "no exception";
    } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_TRUE(contains(msg, name)) << msg;
        EXPECT_TRUE(contains(msg, phrase)) << "expected '" << phrase << "' in: " << msg;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than glint::Error: " << e.what();
    }
}

/// Every array that is per vertex or per triangle has the right length.
inline void expect_consistent_geometry(const Geometry& s, std::size_t materials) {
    const std::size_t n = s.positions.size();
    EXPECT_EQ(s.normals.size(), n);
    EXPECT_EQ(s.texcoords0.size(), n);
    EXPECT_EQ(s.texcoords1.size(), n);
    EXPECT_EQ(s.colors.size(), n);
    EXPECT_EQ(s.triangle_materials.size(), s.triangles.size());
    for (const glm::uvec3& t : s.triangles) {
        EXPECT_LT(t.x, n);
        EXPECT_LT(t.y, n);
        EXPECT_LT(t.z, n);
    }
    for (uint32_t m : s.triangle_materials) EXPECT_LT(m, materials);
}

/// Every array the right size, every index in range: the scene's own geometry, each instanced
/// mesh, and each instance's mesh.
inline void expect_consistent(const Scene& s) {
    ASSERT_FALSE(s.materials.empty());
    expect_consistent_geometry(s, s.materials.size());
    for (const Geometry& mesh : s.instanced_meshes)
        expect_consistent_geometry(mesh, s.materials.size());
    for (const Instance& instance : s.instances)
        EXPECT_LT(instance.mesh, s.instanced_meshes.size());
}

// === Compressed files: the same scene as scenes/multi_camera.gltf, up to quantization =========

inline Scene multi_camera_scene() {
    return load_gltf(std::filesystem::path(GLINT_SOURCE_DIR) / "scenes" / "multi_camera.gltf");
}

inline glm::vec3 centroid(const Scene& s, std::size_t i) {
    const Triangle t = s.triangle(i);
    return (t.p0 + t.p1 + t.p2) / 3.0f;
}

/// Every triangle of `a` has one in `b` with its centroid within `tolerance` (compressors
/// reorder points and faces, and quantize positions), and both have as many.
inline void expect_same_triangles(const Scene& a, const Scene& b, float tolerance) {
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t i = 0; i < a.triangles.size(); ++i) {
        float best = 1e30f;
        for (std::size_t j = 0; j < b.triangles.size(); ++j)
            best = std::min(best, glm::length(centroid(a, i) - centroid(b, j)));
        EXPECT_LE(best, tolerance) << "triangle " << i;
    }
}

/// `twin`, a compressed copy of scenes/multi_camera.gltf, loads cleanly as the same scene: the
/// same triangles both ways, bounds and cameras, within `tolerance`.
inline void expect_multi_camera_twin(const Scene& twin, float tolerance) {
    const Scene plain = multi_camera_scene();
    expect_consistent(twin);
    EXPECT_TRUE(twin.warnings.empty()) << twin.warnings.front();
    expect_same_triangles(twin, plain, tolerance);
    expect_same_triangles(plain, twin, tolerance);
    EXPECT_LT(glm::length(twin.bounds.lo - plain.bounds.lo), tolerance);
    EXPECT_LT(glm::length(twin.bounds.hi - plain.bounds.hi), tolerance);
    EXPECT_EQ(twin.cameras.size(), plain.cameras.size());
}

/// The message of the glint::Error that loading `file` throws, or "(loaded)".
inline std::string load_error(const std::filesystem::path& file) {
    try {
        load_gltf(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "(loaded)";
}

// === Bad-input corpus (tests/data/gltf/bad/, written by make_fixtures.py's bad_inputs()) =======
// Fatal cases throw one glint::Error whose message is a single line "<file>: <where>: <what>";
// recoverable cases ("warn_*" and the degenerate triangles) load with one warning and keep
// every good triangle, and render without dropped samples.

/// The message of the glint::Error that loading bad/`name` throws ("" and a failure if none).
inline std::string bad_input_error(const std::string& name) {
    try {
        load("bad/" + name);
        ADD_FAILURE() << name << ": loaded without an error";
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << name << ": threw something other than glint::Error: " << e.what();
    }
    return "";
}

/// Loading bad/`name` fails with the one-line "<path>: ..." message containing `phrase`.
inline void expect_bad_input(const std::string& name, const std::string& phrase) {
    SCOPED_TRACE(name);
    const std::string msg = bad_input_error(name);
    EXPECT_EQ(msg.rfind(fixture("bad/" + name).string() + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(contains(msg, phrase)) << "expected '" << phrase << "' in: " << msg;
}

/// The scene has exactly one warning, naming the file and containing `phrase`.
inline void expect_one_warning(const Scene& s, const std::string& name, const std::string& phrase) {
    ASSERT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
    EXPECT_EQ(s.warnings[0].rfind(fixture("bad/" + name).string() + ": ", 0), 0u) << s.warnings[0];
    EXPECT_TRUE(contains(s.warnings[0], phrase))
        << "expected '" << phrase << "' in: " << s.warnings[0];
}

/// The quad the recoverable cases share: two triangles over (0,0,0)-(1,1,0).
inline void expect_quad(const Scene& s, std::size_t triangles = 2) {
    expect_consistent(s);
    EXPECT_EQ(s.triangles.size(), triangles);
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(0, 0, 0)));
}

/// bad/`name` loads its quad with one warning containing `phrase` and no texture.
inline void expect_untextured_quad(const std::string& name, const std::string& phrase) {
    SCOPED_TRACE(name);
    const Scene s = load("bad/" + name);
    expect_quad(s);
    expect_one_warning(s, name, phrase);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].base_color_texture.texture, -1);
    EXPECT_TRUE(s.images.empty());
    EXPECT_TRUE(s.textures.empty());
}

/// The sRGB transfer function's inverse (IEC 61966-2-1), in double for a reference value.
inline float srgb_to_linear(int byte) {
    const double c = byte / 255.0;
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

/// Peak resident memory of this process so far, in bytes.
inline long long peak_rss_bytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return (long long)usage.ru_maxrss * 1024;
}

}  // namespace glint
