// KHR_mesh_quantization (src/scene/gltf_attribute_types.cpp, gltf_accessors.cpp): every
// component type the extension allows for POSITION, NORMAL, TANGENT and TEXCOORD_n, decoded to
// the values glTF 2.0 §3.11 defines (extremes and the -128 / -32768 clamp included), from
// 4-byte-aligned strides with junk in the padding; the node transform that dequantizes
// positions; the types no glTF allows refused, and the ones only the extension allows warned
// about when the file does not declare it. Morph target deltas, which the extension widens
// too, are not tested: glint does not read morph targets. Each case is a small glTF written to
// the test's scratch folder.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/gltf_test_helpers.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

// glTF's componentType codes.
enum Component : int { i8 = 5120, u8 = 5121, i16 = 5122, u16 = 5123, u32 = 5125, f32 = 5126 };

int bytes_of(Component c) {
    return c == i8 || c == u8 ? 1 : c == i16 || c == u16 ? 2 : 4;
}

/// One vertex attribute of a three-vertex primitive: raw values, vertex after vertex.
struct Attribute {
    std::string name;
    Component type = f32;
    bool normalized = false;
    std::vector<double> raw;
};

int components_of(const std::string& name) {
    return name == "TANGENT" ? 4 : name.starts_with("TEXCOORD_") ? 2 : 3;
}

/// A one-triangle glTF. Each inner list of `views` is interleaved in one bufferView, each
/// element padded to 4 bytes as glTF requires of vertex attributes, the padding filled with
/// junk that would show if it were read.
struct Model {
    std::vector<std::vector<Attribute>> views;
    std::vector<std::string> extensions = {"KHR_mesh_quantization"};
    nlohmann::json node = nlohmann::json::object();  ///< Transform of the mesh's node.
    nlohmann::json parent;  ///< When not null, a parent node with this transform.
    bool skinned = false;   ///< The mesh's node has a skin (whose one joint is itself).
};

void put(std::vector<unsigned char>& bin, std::size_t at, Component type, double v) {
    unsigned char* p = bin.data() + at;
    auto store = [p](auto x) { std::memcpy(p, &x, sizeof x); };
    switch (type) {
        case i8:
            return store(int8_t(v));
        case u8:
            return store(uint8_t(v));
        case i16:
            return store(int16_t(v));
        case u16:
            return store(uint16_t(v));
        case u32:
            return store(uint32_t(v));
        case f32:
            return store(float(v));
    }
}

/// Writes `m` as <scratch>/<name>.gltf with its .bin; returns the .gltf's path.
fs::path write_model(const Model& m, const std::string& name) {
    using nlohmann::json;
    constexpr int vertices = 3;
    json j = {{"asset", {{"version", "2.0"}}}, {"scene", 0}};
    if (!m.extensions.empty()) j["extensionsUsed"] = m.extensions;
    json attributes = json::object(), views = json::array(), accessors = json::array();
    std::vector<unsigned char> bin;
    for (const std::vector<Attribute>& view : m.views) {
        std::vector<std::size_t> offsets;
        std::size_t stride = 0;
        for (const Attribute& a : view) {
            offsets.push_back(stride);
            stride += (components_of(a.name) * bytes_of(a.type) + 3) / 4 * 4;
        }
        const std::size_t start = bin.size();
        bin.resize(start + vertices * stride, 0xA5);
        for (std::size_t k = 0; k < view.size(); ++k) {
            const Attribute& a = view[k];
            const int n = components_of(a.name);
            EXPECT_EQ(a.raw.size(), std::size_t(vertices * n)) << a.name;
            for (std::size_t i = 0; i < a.raw.size(); ++i)
                put(bin, start + (i / n) * stride + offsets[k] + (i % n) * bytes_of(a.type), a.type,
                    a.raw[i]);
            attributes[a.name] = accessors.size();
            json acc = {{"bufferView", views.size()},
                        {"byteOffset", offsets[k]},
                        {"componentType", int(a.type)},
                        {"count", vertices},
                        {"type", n == 2   ? "VEC2"
                                 : n == 3 ? "VEC3"
                                          : "VEC4"}};
            if (a.normalized) acc["normalized"] = true;
            accessors.push_back(acc);
        }
        views.push_back({{"buffer", 0},
                         {"byteOffset", start},
                         {"byteLength", vertices * stride},
                         {"byteStride", stride},
                         {"target", 34962}});
    }
    json node = m.node;
    node["mesh"] = 0;
    if (m.skinned) {
        // tinygltf requires inverseBindMatrices, which glTF makes optional: one identity.
        const std::size_t start = bin.size();
        bin.resize(start + 64, 0);
        for (int d = 0; d < 4; ++d) put(bin, start + 20 * d, f32, 1.0);
        views.push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", 64}});
        accessors.push_back({{"bufferView", views.size() - 1},
                             {"componentType", int(f32)},
                             {"count", 1},
                             {"type", "MAT4"}});
        node["skin"] = 0;
        j["skins"] = {{{"joints", {0}}, {"inverseBindMatrices", accessors.size() - 1}}};
    }
    j["nodes"] = json::array({node});
    if (m.parent.is_null()) {
        j["scenes"] = {{{"nodes", {0}}}};
    } else {
        json parent = m.parent;
        parent["children"] = {0};
        j["nodes"].push_back(parent);
        j["scenes"] = {{{"nodes", {1}}}};
    }
    j["meshes"] = {{{"name", "quantized"}, {"primitives", {{{"attributes", attributes}}}}}};
    j["accessors"] = accessors;
    j["bufferViews"] = views;
    j["buffers"] = {{{"byteLength", bin.size()}, {"uri", name + ".bin"}}};
    const fs::path dir = test_scratch_dir("gltf_quantization");
    std::ofstream(dir / (name + ".bin"), std::ios::binary)
        .write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
    std::ofstream(dir / (name + ".gltf")) << j.dump(1);
    return dir / (name + ".gltf");
}

// The float attributes a case does not test: a triangle in z = 0 facing +Z.
const Attribute float_positions{"POSITION", f32, false, {0, 0, 0, 1, 0, 0, 0, 1, 0}};
const Attribute float_normals{"NORMAL", f32, false, {0, 0, 1, 0, 0, 1, 0, 0, 1}};

/// The primitive with `tested` in a bufferView of its own, and the float attributes it needs.
Model model_with(const Attribute& tested) {
    Model m;
    m.views.push_back({tested});
    if (tested.name != "POSITION") m.views.push_back({float_positions});
    if (tested.name == "TANGENT") m.views.push_back({float_normals});  // Else ignored.
    return m;
}

// --- Every allowed combination, decoded ------------------------------------------------------

/// One attribute in one encoding, and the floats it must decode to.
struct Case {
    const char* label;
    Attribute attribute;
    std::vector<float> expected;
};

void PrintTo(const Case& c, std::ostream* os) {
    *os << c.label;
}

// Raw values with the extremes of each type, three vertices of three components.
const std::vector<double> i8_xyz = {-128, 0, 127, -127, 64, -1, 127, -64, 1};
const std::vector<double> u8_xyz = {0, 255, 128, 255, 0, 1, 17, 34, 255};
const std::vector<double> i16_xyz = {-32768, 0, 32767, -32767, 16384, -1, 32767, -16384, 1};
const std::vector<double> u16_xyz = {0, 65535, 32768, 65535, 0, 1, 4369, 8738, 65535};
// Directions whose decoded value shows the clamp: (-128, 127) is (-1, 1), not (-1.008, 1).
const std::vector<double> i8_dir = {-128, 127, 0, 64, 0, -128, 0, -127, 0};
const std::vector<double> i16_dir = {-32768, 32767, 0, 16384, 0, -32768, 0, -32767, 0};
const std::vector<float> i8_dir_n = {-1, 1, 0, 64 / 127.0f, 0, -1, 0, -1, 0};
const std::vector<float> i16_dir_n = {-1, 1, 0, 16384 / 32767.0f, 0, -1, 0, -1, 0};
// Tangents: directions like those above, with w = +1, -1 (from -128) and -1.
const std::vector<double> i8_tan = {-128, 127, 0, 127, 64, 0, -128, -128, 0, -127, 0, -127};
const std::vector<double> i16_tan = {-32768, 32767,  0, 32767,  16384, 0,
                                     -32768, -32768, 0, -32767, 0,     -32767};
const std::vector<float> i8_tan_n = {-1, 1, 0, 1, 64 / 127.0f, 0, -1, -1, 0, -1, 0, -1};
const std::vector<float> i16_tan_n = {-1, 1, 0, 1, 16384 / 32767.0f, 0, -1, -1, 0, -1, 0, -1};
// Texture coordinates, three vertices of two components.
const std::vector<double> i8_uv = {-128, 127, -127, 0, 64, -1};
const std::vector<double> u8_uv = {0, 255, 128, 1, 255, 17};
const std::vector<double> i16_uv = {-32768, 32767, -32767, 0, 16384, -1};
const std::vector<double> u16_uv = {0, 65535, 32768, 1, 65535, 4369};

std::vector<float> as_floats(const std::vector<double>& v) {
    return {v.begin(), v.end()};
}

std::vector<float> divided(const std::vector<double>& v, float by) {
    std::vector<float> out;
    for (double x : v) out.push_back(float(x) / by);
    return out;
}

const std::vector<Case> allowed_cases = {
    // POSITION: float, and every 8- and 16-bit type, normalized or not.
    {"POSITION_float",
     {"POSITION", f32, false, {0.5, -2, 3, 1e-3, 4, 0, -7, 0, 1}},
     {0.5f, -2, 3, 1e-3f, 4, 0, -7, 0, 1}},
    {"POSITION_byte", {"POSITION", i8, false, i8_xyz}, as_floats(i8_xyz)},
    {"POSITION_byte_normalized",
     {"POSITION", i8, true, i8_xyz},
     {-1, 0, 1, -1, 64 / 127.0f, -1 / 127.0f, 1, -64 / 127.0f, 1 / 127.0f}},
    {"POSITION_unsigned_byte", {"POSITION", u8, false, u8_xyz}, as_floats(u8_xyz)},
    {"POSITION_unsigned_byte_normalized", {"POSITION", u8, true, u8_xyz}, divided(u8_xyz, 255)},
    {"POSITION_short", {"POSITION", i16, false, i16_xyz}, as_floats(i16_xyz)},
    {"POSITION_short_normalized",
     {"POSITION", i16, true, i16_xyz},
     {-1, 0, 1, -1, 16384 / 32767.0f, -1 / 32767.0f, 1, -16384 / 32767.0f, 1 / 32767.0f}},
    {"POSITION_unsigned_short", {"POSITION", u16, false, u16_xyz}, as_floats(u16_xyz)},
    {"POSITION_unsigned_short_normalized",
     {"POSITION", u16, true, u16_xyz},
     divided(u16_xyz, 65535)},
    // NORMAL and TANGENT: float, normalized byte, normalized short.
    {"NORMAL_float",
     {"NORMAL", f32, false, {0, 0, 1, 0.6, 0, 0.8, -1, 0, 0}},
     {0, 0, 1, 0.6f, 0, 0.8f, -1, 0, 0}},
    {"NORMAL_byte_normalized", {"NORMAL", i8, true, i8_dir}, i8_dir_n},
    {"NORMAL_short_normalized", {"NORMAL", i16, true, i16_dir}, i16_dir_n},
    {"TANGENT_float",
     {"TANGENT", f32, false, {1, 0, 0, 1, 0, 1, 0, -1, 0.6, 0.8, 0, 1}},
     {1, 0, 0, 1, 0, 1, 0, -1, 0.6f, 0.8f, 0, 1}},
    {"TANGENT_byte_normalized", {"TANGENT", i8, true, i8_tan}, i8_tan_n},
    {"TANGENT_short_normalized", {"TANGENT", i16, true, i16_tan}, i16_tan_n},
    // TEXCOORD_n: float, and every 8- and 16-bit type, normalized or not.
    {"TEXCOORD_0_float",
     {"TEXCOORD_0", f32, false, {0.25, 0.5, -1, 2, 0, 1}},
     {0.25f, 0.5f, -1, 2, 0, 1}},
    {"TEXCOORD_0_byte", {"TEXCOORD_0", i8, false, i8_uv}, as_floats(i8_uv)},
    {"TEXCOORD_0_byte_normalized",
     {"TEXCOORD_0", i8, true, i8_uv},
     {-1, 1, -1, 0, 64 / 127.0f, -1 / 127.0f}},
    {"TEXCOORD_0_unsigned_byte", {"TEXCOORD_0", u8, false, u8_uv}, as_floats(u8_uv)},
    {"TEXCOORD_0_unsigned_byte_normalized", {"TEXCOORD_0", u8, true, u8_uv}, divided(u8_uv, 255)},
    {"TEXCOORD_0_short", {"TEXCOORD_0", i16, false, i16_uv}, as_floats(i16_uv)},
    {"TEXCOORD_0_short_normalized",
     {"TEXCOORD_0", i16, true, i16_uv},
     {-1, 1, -1, 0, 16384 / 32767.0f, -1 / 32767.0f}},
    {"TEXCOORD_0_unsigned_short", {"TEXCOORD_0", u16, false, u16_uv}, as_floats(u16_uv)},
    {"TEXCOORD_0_unsigned_short_normalized",
     {"TEXCOORD_0", u16, true, u16_uv},
     divided(u16_uv, 65535)},
    {"TEXCOORD_1_short_normalized",
     {"TEXCOORD_1", i16, true, i16_uv},
     {-1, 1, -1, 0, 16384 / 32767.0f, -1 / 32767.0f}},
    {"TEXCOORD_1_unsigned_byte", {"TEXCOORD_1", u8, false, u8_uv}, as_floats(u8_uv)},
};

/// Vertex i of the scene's attribute `name`, as four floats (unused ones zero).
glm::vec4 loaded(const Scene& s, const std::string& name, std::size_t i) {
    if (name == "POSITION") return glm::vec4(s.positions[i], 0);
    if (name == "NORMAL") return glm::vec4(s.normals[i], 0);
    if (name == "TANGENT") return s.tangents[i];
    if (name == "TEXCOORD_0") return glm::vec4(s.texcoords0[i], 0, 0);
    return glm::vec4(s.texcoords1[i], 0, 0);
}

class AllowedEncoding : public ::testing::TestWithParam<Case> {};

TEST_P(AllowedEncoding, DecodesToTheValuesGltfDefines) {
    const Case& c = GetParam();
    const Scene s = load_gltf(write_model(model_with(c.attribute), c.label));
    expect_consistent(s);
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    ASSERT_EQ(s.positions.size(), 3u);
    const std::string& name = c.attribute.name;
    const int n = components_of(name);
    for (std::size_t i = 0; i < 3; ++i) {
        glm::vec4 want(0);
        for (int k = 0; k < n; ++k) want[k] = c.expected[i * n + k];
        // The scene keeps unit normals and tangent directions: compare with the decoded
        // direction normalised (which still tells -1 from -128 / 127 when y is 1).
        if (name == "NORMAL" || name == "TANGENT") {
            const glm::vec3 d = glm::normalize(glm::vec3(want));
            want = glm::vec4(d, want.w);
        }
        // Exact up to the rounding of one float division (and of the normalisation).
        EXPECT_TRUE(near(loaded(s, name, i), want, 1e-6f * std::max(1.0f, glm::length(want))))
            << "vertex " << i;
    }
}

INSTANTIATE_TEST_SUITE_P(GltfQuantization, AllowedEncoding, ::testing::ValuesIn(allowed_cases),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(GltfQuantization, InterleavedWithPaddingAsGltfTransformWritesIt) {
    // POSITION u16 (6 + 2 padding), NORMAL i8n (3 + 1), TANGENT i8n, TEXCOORD_0 u16n in one
    // 20-byte stride.
    Model m;
    m.views.push_back({{"POSITION", u16, false, u16_xyz},
                       {"NORMAL", i8, true, i8_dir},
                       {"TANGENT", i8, true, i8_tan},
                       {"TEXCOORD_0", u16, true, u16_uv}});
    const Scene s = load_gltf(write_model(m, "interleaved"));
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    ASSERT_EQ(s.positions.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        SCOPED_TRACE(i);
        EXPECT_TRUE(near(s.positions[i],
                         glm::vec3(u16_xyz[3 * i], u16_xyz[3 * i + 1], u16_xyz[3 * i + 2]), 0));
        const glm::vec3 n(i8_dir_n[3 * i], i8_dir_n[3 * i + 1], i8_dir_n[3 * i + 2]);
        EXPECT_TRUE(near(s.normals[i], glm::normalize(n)));
        const glm::vec3 t(i8_tan_n[4 * i], i8_tan_n[4 * i + 1], i8_tan_n[4 * i + 2]);
        EXPECT_TRUE(near(s.tangents[i], glm::vec4(glm::normalize(t), i8_tan_n[4 * i + 3])));
        EXPECT_TRUE(near(s.texcoords0[i],
                         glm::vec2(u16_uv[2 * i] / 65535.0f, u16_uv[2 * i + 1] / 65535.0f)));
    }
}

// --- The node transform dequantizes ----------------------------------------------------------

TEST(GltfQuantization, NodeScaleAndTranslationGiveWorldPositions) {
    // As gltf-transform quantize writes it: unsigned short positions on a grid, the node
    // mapping the grid back onto the model's box (here [-1, 1] x [0, 2] x [-0.5, 1.5]).
    const double scale = 2.0 / 65535, tx = -1, ty = 0, tz = -0.5;
    Model m = model_with({"POSITION", u16, false, u16_xyz});
    m.views.push_back({{"NORMAL", i8, true, i8_dir}});
    m.node = {{"translation", {tx, ty, tz}}, {"scale", {scale, scale, scale}}};
    const Scene s = load_gltf(write_model(m, "dequantized"));
    ASSERT_EQ(s.positions.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const glm::vec3 want(tx + scale * u16_xyz[3 * i], ty + scale * u16_xyz[3 * i + 1],
                             tz + scale * u16_xyz[3 * i + 2]);
        EXPECT_TRUE(near(s.positions[i], want, 2e-7f)) << i;
        // A uniform scale leaves the normals' directions alone.
        const glm::vec3 n(i8_dir_n[3 * i], i8_dir_n[3 * i + 1], i8_dir_n[3 * i + 2]);
        EXPECT_TRUE(near(s.normals[i], glm::normalize(n))) << i;
    }
    EXPECT_TRUE(near(s.bounds.lo, glm::vec3(-1, 0, tz + scale), 2e-7f));  // z: 1 is least.
    EXPECT_TRUE(near(s.bounds.hi, glm::vec3(1, 2, 1.5f), 2e-7f));
}

TEST(GltfQuantization, DequantizingNodeUnderAParentAsInAnimatedMorphCube) {
    // Normalized short positions, dequantized by the child (scale 4, translation 1, 2, 3),
    // then placed by a parent that scales by 0.5 and turns 90 degrees about +Z.
    Model m = model_with({"POSITION", i16, true, i16_xyz});
    m.node = {{"translation", {1, 2, 3}}, {"scale", {4, 4, 4}}};
    const double h = std::sqrt(0.5);
    m.parent = {{"rotation", {0, 0, h, h}}, {"scale", {0.5, 0.5, 0.5}}};
    const Scene s = load_gltf(write_model(m, "dequantized_child"));
    ASSERT_EQ(s.positions.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const auto q = [&](int k) { return std::max(i16_xyz[3 * i + k] / 32767.0, -1.0); };
        const glm::vec3 local(1 + 4 * q(0), 2 + 4 * q(1), 3 + 4 * q(2));
        const glm::vec3 want = 0.5f * glm::vec3(-local.y, local.x, local.z);
        EXPECT_TRUE(near(s.positions[i], want, 1e-6f)) << i;
    }
}

// --- Types glTF does not allow, and the extension left undeclared ----------------------------

/// Loading `path` throws glint::Error saying exactly "<path>: <what>".
void expect_error(const fs::path& path, const std::string& what) {
    try {
        load_gltf(path);
        ADD_FAILURE() << path << ": loaded without an error";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), path.string() + ": " + what);
    }
}

struct Refused {
    const char* label;
    Attribute attribute;
    const char* message;  ///< After "<file>: mesh 0 'quantized' primitive 0: ".
};

void PrintTo(const Refused& c, std::ostream* os) {
    *os << c.label;
}

const std::vector<Refused> refused_cases = {
    {"NORMAL_byte",
     {"NORMAL", i8, false, i8_dir},
     "NORMAL (accessor 0) is byte, which glTF does not allow; NORMAL may be float, or with "
     "KHR_mesh_quantization normalized byte or normalized short"},
    {"NORMAL_unsigned_byte_normalized",
     {"NORMAL", u8, true, u8_xyz},
     "NORMAL (accessor 0) is normalized unsigned byte, which glTF does not allow; NORMAL may "
     "be float, or with KHR_mesh_quantization normalized byte or normalized short"},
    {"NORMAL_short",
     {"NORMAL", i16, false, i16_dir},
     "NORMAL (accessor 0) is short, which glTF does not allow; NORMAL may be float, or with "
     "KHR_mesh_quantization normalized byte or normalized short"},
    {"TANGENT_unsigned_byte",
     {"TANGENT", u8, false, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}},
     "TANGENT (accessor 0) is unsigned byte, which glTF does not allow; TANGENT may be float, "
     "or with KHR_mesh_quantization normalized byte or normalized short"},
    {"TANGENT_unsigned_short_normalized",
     {"TANGENT", u16, true, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}},
     "TANGENT (accessor 0) is normalized unsigned short, which glTF does not allow; TANGENT "
     "may be float, or with KHR_mesh_quantization normalized byte or normalized short"},
    {"POSITION_unsigned_int",
     {"POSITION", u32, false, u8_xyz},
     "POSITION (accessor 0) is unsigned int, which glTF does not allow; POSITION may be "
     "float, or with KHR_mesh_quantization byte, normalized byte, unsigned byte, normalized "
     "unsigned byte, short, normalized short, unsigned short or normalized unsigned short"},
    {"TEXCOORD_0_unsigned_int",
     {"TEXCOORD_0", u32, false, u8_uv},
     "TEXCOORD_0 (accessor 0) is unsigned int, which glTF does not allow; TEXCOORD_0 may be "
     "float, normalized unsigned byte or normalized unsigned short, or with "
     "KHR_mesh_quantization byte, normalized byte, unsigned byte, short, normalized short or "
     "unsigned short"},
    {"COLOR_0_byte_normalized",
     {"COLOR_0", i8, true, i8_xyz},
     "COLOR_0 (accessor 0) is normalized byte, which glTF does not allow; COLOR_0 may be "
     "float, normalized unsigned byte or normalized unsigned short"},
};

class RefusedEncoding : public ::testing::TestWithParam<Refused> {};

TEST_P(RefusedEncoding, IsAnErrorNamingMeshPrimitiveAttributeAndType) {
    const Refused& c = GetParam();
    expect_error(write_model(model_with(c.attribute), c.label),
                 std::string("mesh 0 'quantized' primitive 0: ") + c.message);
}

INSTANTIATE_TEST_SUITE_P(GltfQuantization, RefusedEncoding, ::testing::ValuesIn(refused_cases),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(GltfQuantization, UndeclaredExtensionIsReadWithOneWarning) {
    // Quantized POSITION and NORMAL without KHR_mesh_quantization in extensionsUsed: invalid
    // glTF, but the data can mean only one thing, so it is read, with one warning for the file.
    Model m;
    m.views.push_back({{"POSITION", i16, false, i16_xyz}});
    m.views.push_back({{"NORMAL", i8, true, i8_dir}});
    m.views.push_back({{"TEXCOORD_0", u16, true, u16_uv}});  // Core glTF allows this one.
    m.extensions.clear();
    const fs::path path = write_model(m, "undeclared");
    const Scene s = load_gltf(path);
    ASSERT_EQ(s.warnings.size(), 1u) << ::testing::PrintToString(s.warnings);
    EXPECT_EQ(s.warnings[0],
              path.string() +
                  ": mesh 0 'quantized' primitive 0: NORMAL (accessor 1) is normalized byte, "
                  "which glTF allows only with KHR_mesh_quantization, and the file does not "
                  "declare it in extensionsUsed; read as that extension defines (and 1 more "
                  "attribute like it)");
    ASSERT_EQ(s.positions.size(), 3u);
    EXPECT_TRUE(near(s.positions[0], glm::vec3(-32768, 0, 32767), 0));
    EXPECT_TRUE(near(s.normals[0], glm::normalize(glm::vec3(-1, 1, 0))));
}

TEST(GltfQuantization, SkinnedQuantizedMeshIsNotWarnedAbout) {
    // gltf-transform quantize dequantizes a skinned mesh in its inverseBindMatrices, which
    // glint applies with the skin (gltf_skin_test.cpp): nothing to warn about.
    Model m = model_with({"POSITION", i16, true, i16_xyz});
    m.skinned = true;
    const Scene s = load_gltf(write_model(m, "skinned"));
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
}

TEST(GltfQuantization, CoreTypesNeedNoExtension) {
    Model m;
    m.views.push_back({float_positions});
    m.views.push_back({{"TEXCOORD_0", u8, true, u8_uv}});
    m.views.push_back({{"TEXCOORD_1", u16, true, u16_uv}});
    m.extensions.clear();
    const Scene s = load_gltf(write_model(m, "core"));
    EXPECT_TRUE(s.warnings.empty()) << ::testing::PrintToString(s.warnings);
    EXPECT_TRUE(near(s.texcoords1[2], glm::vec2(1, 4369 / 65535.0f)));
}

}  // namespace
}  // namespace glint
