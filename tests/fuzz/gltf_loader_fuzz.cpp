// libFuzzer target for the glTF loading path: load_gltf on arbitrary bytes (a .glb if they start
// with its magic, else .gltf JSON, as for any file), then the binary and the 8-wide BVH over the
// result and a few rays through both (with instancing, through the tree of instances too); with
// animations, also posed by all of them. glint::Error is
// the expected answer to bad input; anything else (another exception, a crash, an ASan or UBSan
// report, a hang, an inconsistent Scene, the two trees disagreeing on a hit) is a bug. Build and
// run it with scripts/fuzz.

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <optional>
#include <string>
#include <vector>

#include "accel/bvh.h"
#include "accel/instanced_bvh.h"
#include "accel/wide_bvh.h"
#include "base/error.h"
#include "scene/gltf_loader.h"
#include "scene/texture.h"

namespace {

namespace fs = std::filesystem;

// A directory of this process's own: relative URIs in the input resolve to nothing there, and
// parallel fuzzing jobs never share an input file. Removed at exit.
std::string work_dir;

void remove_work_dir() {
    std::error_code ec;
    fs::remove_all(work_dir, ec);
}

[[noreturn]] void bug(const char* what) {
    std::fprintf(stderr, "gltf_loader_fuzz: %s\n", what);
    std::abort();
}

/// The same for one geometry: the scene's own, or an instanced mesh.
void check_consistent(const glint::Geometry& s, std::size_t materials) {
    const std::size_t n = s.positions.size();
    if (s.normals.size() != n || s.texcoords0.size() != n || s.texcoords1.size() != n ||
        s.colors.size() != n || s.tangents.size() != n)
        bug("Scene: per-vertex arrays differ in length");
    if (s.triangle_materials.size() != s.triangles.size() ||
        s.triangle_uv_density.size() != s.triangles.size())
        bug("Scene: per-triangle arrays differ in length");
    for (const glm::uvec3& t : s.triangles)
        if (t.x >= n || t.y >= n || t.z >= n) bug("Scene: triangle index out of range");
    for (uint32_t m : s.triangle_materials)
        if (m >= materials) bug("Scene: material index out of range");
}

/// What the renderer relies on without checking: every index refers to something that exists.
void check_consistent(const glint::Scene& s) {
    if (s.mip_levels.size() != s.images.size()) bug("Scene: one mipmap chain per image");
    if (s.materials.empty()) bug("Scene: no default material");
    check_consistent(static_cast<const glint::Geometry&>(s), s.materials.size());
    for (const glint::Geometry& mesh : s.instanced_meshes)
        check_consistent(mesh, s.materials.size());
    for (const glint::Instance& instance : s.instances)
        if (instance.mesh >= s.instanced_meshes.size()) bug("Scene: instance of no mesh");
    for (const glint::Material& m : s.materials)
        for (int t : {m.base_color_texture.texture, m.emissive_texture.texture,
                      m.metallic_roughness_texture.texture, m.normal_texture.texture,
                      m.occlusion_texture.texture, m.specular_texture.texture,
                      m.specular_color_texture.texture, m.transmission_texture.texture})
            if (t >= int(s.textures.size())) bug("Scene: texture index out of range");
    for (const glint::Texture& t : s.textures)
        if (t.image >= s.images.size()) bug("Scene: image index out of range");
}

/// Rays from outside the scene's bounds through its centre and towards its first triangles,
/// each with a shadow ray back from what it hits, through the binary BVH and the renderer's
/// 4-wide one. They must agree on whether a ray hits, and any-hit must agree with nearest-hit.
/// The nearest t is not compared: for a ray (nearly) in a triangle's plane the intersector's t
/// is ill-conditioned and can fall outside the triangle's box, and then each tree's culling
/// decides which of several hits it reports.
void trace(const glint::Scene& scene) {
    const std::vector<glint::Triangle> triangles = glint::geometry_triangles(scene);
    const glint::Bvh bvh(triangles);
    const glint::WideBvh wide(triangles);
    auto check = [&](const glint::Ray& ray) {
        const std::optional<glint::Hit> hit = bvh.intersect(ray);
        if (wide.intersect(ray).has_value() != hit.has_value())
            bug("Bvh and WideBvh disagree on whether a ray hits");
        if (bvh.occluded(ray) != hit.has_value() || wide.occluded(ray) != hit.has_value())
            bug("occluded() disagrees with intersect()");
        return hit;
    };
    const glm::vec3 centre = scene.bounds.centre();
    const float radius = 2.0f * glm::length(scene.bounds.diagonal()) + 1.0f;
    auto shoot = [&](glm::vec3 origin, glm::vec3 target) {
        const glint::Ray ray{origin, glm::normalize(target - origin)};
        if (const auto hit = check(ray)) {
            const glm::vec3 p = ray.origin + hit->t * ray.dir;
            check(glint::Ray{p, -ray.dir, 1e-4f * hit->t, hit->t});
        }
    };
    for (const glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),
                              glm::vec3(-0.48f, 0.6f, -0.64f)})
        shoot(centre + radius * d, centre);
    for (std::size_t i = 0; i < std::min<std::size_t>(scene.triangles.size(), 4); ++i) {
        const glint::Triangle t = scene.triangle(i);
        shoot(centre + radius * glm::vec3(0.36f, 0.48f, 0.8f), (t.p0 + t.p1 + t.p2) / 3.0f);
    }
    // Instances: each mesh's tree under the tree of instances, whose any-hit and nearest-hit
    // queries must agree, and whose hits must name a triangle of the instance's mesh. A ray
    // through copies that all overlap traverses every one of them (the fixture of 12288 copies
    // of 4096 triangles at one point tests 50 million triangles a ray), so this stays with
    // scenes of up to 2^14 instances and 2^20 drawn triangles, as the flat trace stays within
    // the memory budget.
    if (scene.instances.empty() || scene.instances.size() > (std::size_t(1) << 14) ||
        glint::drawn_triangles(scene) > (std::size_t(1) << 20))
        return;
    std::vector<glint::WideBvh> meshes;
    std::vector<const glint::Accelerator*> traced;
    std::vector<glint::Aabb> bounds;
    for (const glint::Geometry& mesh : scene.instanced_meshes) {
        const std::vector<glint::Triangle> local = glint::geometry_triangles(mesh);
        meshes.emplace_back(local);
        glint::Aabb box;
        for (const glint::Triangle& t : local)
            if (glint::is_finite(t)) box.extend(glint::bounds_of(t));
        bounds.push_back(box);
    }
    for (const glint::WideBvh& m : meshes) traced.push_back(&m);
    const glint::InstancedBvh instanced(&wide, traced, bounds, scene.instances);
    for (const glm::vec3 d : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),
                              glm::vec3(-0.48f, 0.6f, -0.64f)}) {
        const glint::Ray ray{centre + radius * d, -d};
        const std::optional<glint::Hit> hit = instanced.intersect(ray);
        if (instanced.occluded(ray) != hit.has_value())
            bug("InstancedBvh: occluded() disagrees with intersect()");
        if (hit && hit->instance != glint::no_instance &&
            hit->prim >=
                scene.instanced_meshes[scene.instances[hit->instance].mesh].triangles.size())
            bug("InstancedBvh: a hit on a triangle its instance's mesh does not have");
    }
}

/// A few lookups per texture, inside, outside and far outside [0, 1]^2.
void sample(const glint::Scene& scene) {
    for (const glint::Texture& t : scene.textures)
        for (const glm::vec2 uv :
             {glm::vec2(0.3f, 0.7f), glm::vec2(-1.25f, 2.5f), glm::vec2(1e9f, -1e9f)})
            for (const float lod : {0.0f, 0.5f, 3.7f, 1e30f})
                glint::sample_texture(scene.images[t.image], scene.mip_levels[t.image], t.sampler,
                                      uv, lod);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    std::string dir = (fs::temp_directory_path() / "glint-fuzz-XXXXXX").string();
    if (!mkdtemp(dir.data())) {
        std::perror("gltf_loader_fuzz: mkdtemp");
        std::exit(1);
    }
    work_dir = dir;
    std::atexit(remove_work_dir);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const fs::path file = fs::path(work_dir) / "input.gltf";
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    // Under libFuzzer's -rss_limit_mb=2048 (scripts/fuzz), the loader must refuse a scene too
    // large for it as it refuses one too large for the machine: a small file can ask for
    // gigabytes through instancing and data-less accessors.
    glint::LoadOptions options;
    options.memory_budget = std::size_t(256) << 20;
    try {
        const glint::Scene scene = glint::load_gltf(file, options);
        check_consistent(scene);
        trace(scene);
        sample(scene);
        if (!scene.animations.empty()) {
            // Every animation at once, at a time between keys, so that sampling runs too.
            glint::LoadOptions posed = options;
            posed.anim_time = 0.37;
            posed.animation = "all";
            glint::AnimatedGltf animated(file, posed);
            check_consistent(animated.scene());
            // A sequence's next frame: re-posed from the loaded file, it must hold exactly
            // the triangles a fresh load at that time gives.
            animated.pose(1.61);
            check_consistent(animated.scene());
            posed.anim_time = 1.61;
            // Compared as bits: a NaN vertex (its triangles dropped) is kept as it is.
            const glint::Scene fresh = glint::load_gltf(file, posed);
            auto same_bits = [](const auto& a, const auto& b) {
                // memcmp may not be given the null data() of an empty vector.
                return a.size() == b.size() &&
                       (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
            };
            bool same = same_bits(animated.scene().positions, fresh.positions) &&
                        same_bits(animated.scene().instances, fresh.instances) &&
                        animated.scene().instanced_meshes.size() == fresh.instanced_meshes.size();
            for (std::size_t m = 0; same && m < fresh.instanced_meshes.size(); ++m)
                same = same_bits(animated.scene().instanced_meshes[m].positions,
                                 fresh.instanced_meshes[m].positions);
            if (!same) {
                std::fprintf(stderr, "gltf_loader_fuzz: a re-pose differs from a fresh load\n");
                std::abort();
            }
        }
    } catch (const glint::Error&) {
        // Bad input, reported the way the command line reports it: expected.
    }
    fs::remove(file);
    return 0;
}
