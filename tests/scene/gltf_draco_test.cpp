// Compressed glTF (src/scene/gltf_draco.cpp, gltf_file.cpp): KHR_draco_mesh_compression decoded
// into the same scene as the uncompressed file, in .gltf and .glb; broken Draco data and counts
// that disagree refused with the mesh and primitive named.
// draco_scene.* is scenes/multi_camera.gltf through `gltf-transform draco` (4.5.1), which left
// its two non-triangle primitives uncompressed; tests/data/make_compressed_fixtures.sh.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <iterator>
#include <string>
#include <vector>

#include "scene/gltf_file.h"
#include "scene/gltf_test_helpers.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(GltfDraco, DecodesToTheSceneOfTheUncompressedFile) {
    const Scene draco = load("draco_scene.gltf");
    expect_multi_camera_twin(draco, 1e-3f);
    EXPECT_EQ(draco.materials.size(), multi_camera_scene().materials.size());
}

TEST(GltfDraco, GlbDecodesLikeGltf) {
    const Scene glb = load("draco_scene.glb");
    const Scene gltf = load("draco_scene.gltf");
    expect_same_triangles(glb, gltf, 1e-6f);
    EXPECT_EQ(glb.positions.size(), gltf.positions.size());
}

/// A copy of draco_scene.gltf and .bin in a scratch folder, with `edit` applied to the JSON text
/// and `corrupt` to the binary buffer.
template <class EditJson, class EditBin>
fs::path broken_copy(EditJson edit, EditBin corrupt) {
    const fs::path dir = test_scratch_dir("gltf_draco");
    std::string json = read_text(fixture("draco_scene.gltf"));
    std::string bin = read_text(fixture("draco_scene.bin"));
    edit(json);
    corrupt(bin);
    std::ofstream(dir / "draco_scene.gltf", std::ios::binary) << json;
    std::ofstream(dir / "draco_scene.bin", std::ios::binary) << bin;
    return dir / "draco_scene.gltf";
}

TEST(GltfDraco, BrokenDataIsRefusedNamingMeshAndPrimitive) {
    // Mesh 0 primitive 0's Draco data is bufferView 3, from byte 2600: garbage cannot decode.
    const fs::path file = broken_copy([](std::string&) {},
                                      [](std::string& bin) { bin.replace(2600, 16, 16, '\xff'); });
    const std::string msg = load_error(file);
    EXPECT_EQ(msg.rfind(file.string() + ": mesh 0 primitive 0: KHR_draco_mesh_compression: ", 0),
              0u)
        << msg;
}

TEST(GltfDraco, CountsThatDisagreeWithTheAccessorsAreRefused) {
    // Accessor 0, 36 indices, is mesh 0 primitive 0's (12 triangles).
    const fs::path file = broken_copy(
        [](std::string& json) {
            const std::size_t at = json.find("\"count\": 36", json.find("\"accessors\""));
            json.replace(at, 12, "\"count\": 7");
        },
        [](std::string&) {});
    const std::string msg = load_error(file);
    EXPECT_TRUE(contains(msg, "mesh 0 primitive 0: KHR_draco_mesh_compression: decoded")) << msg;
    EXPECT_TRUE(contains(msg, "declares 7")) << msg;
}

TEST(GltfDraco, APointsPrimitiveDecodesAsAPointCloud) {
    // draco_points.gltf: an uncompressed triangle and a Draco point cloud of a box's 8 corners.
    std::vector<std::string> warnings;
    const tinygltf::Model model = gltf::read_model(fixture("draco_points.gltf"), warnings);
    const tinygltf::Accessor& acc = model.accessors[1];
    ASSERT_GE(acc.bufferView, 0);
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(acc.bufferView)];
    const auto* p = reinterpret_cast<const float*>(
        model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset + acc.byteOffset);
    ASSERT_EQ(acc.count, 8u);
    std::vector<glm::vec3> corners(8);
    for (std::size_t i = 0; i < corners.size(); ++i)
        corners[i] = glm::vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    for (float x : {0.0f, 1.0f})
        for (float y : {0.0f, 2.0f})
            for (float z : {0.0f, 3.0f})
                EXPECT_NE(std::find(corners.begin(), corners.end(), glm::vec3(x, y, z)),
                          corners.end())
                    << x << " " << y << " " << z;
    // The scene skips the points, as it does uncompressed ones, and keeps the triangle.
    const Scene s = load("draco_points.gltf");
    EXPECT_EQ(s.triangles.size(), 1u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_TRUE(contains(s.warnings[0], "mode POINTS skipped")) << s.warnings[0];
}

}  // namespace
}  // namespace glint
