// EXT_meshopt_compression (src/scene/gltf_meshopt.cpp): every mode and filter decoded from
// streams that meshoptimizer's own encoder writes, every field checked before anything is
// decoded, and gltf-transform's output loading as the scene it was made from.
// meshopt_scene.* is scenes/multi_camera.gltf through `gltf-transform meshopt` (4.5.1), which
// also quantizes; tests/data/make_compressed_fixtures.sh.

#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/gltf_meshopt.h"
#include "scene/gltf_test_helpers.h"

namespace glint {
namespace {

using Bytes = std::vector<unsigned char>;

template <class T>
Bytes as_bytes(const std::vector<T>& v) {
    Bytes out(v.size() * sizeof(T));
    std::memcpy(out.data(), v.data(), out.size());
    return out;
}

Bytes encode_vertices(const Bytes& data, std::size_t stride) {
    const std::size_t count = data.size() / stride;
    Bytes out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), data.data(), count, stride));
    return out;
}

Bytes encode_triangles(const std::vector<unsigned>& indices, std::size_t vertices) {
    Bytes out(meshopt_encodeIndexBufferBound(indices.size(), vertices));
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

Bytes encode_sequence(const std::vector<unsigned>& indices, std::size_t vertices) {
    Bytes out(meshopt_encodeIndexSequenceBound(indices.size(), vertices));
    out.resize(meshopt_encodeIndexSequence(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

/// A model as read_model hands it to decode_meshopt: buffer 0 holds the compressed streams,
/// buffer 1 is the fallback they decode into (1 byte, as stub_meshopt_fallbacks leaves it).
struct CompressedModel {
    tinygltf::Model model;
    std::string extension = "EXT_meshopt_compression";

    CompressedModel() { model.buffers.resize(2); }

    /// Adds a view of `count` x `stride` bytes decoded from `stream`; returns its index.
    int add(const Bytes& stream, const std::string& mode, std::size_t count, std::size_t stride,
            const std::string& filter = "NONE") {
        Bytes& source = model.buffers[0].data;
        tinygltf::Value::Object e;
        e["buffer"] = tinygltf::Value(0);
        e["byteOffset"] = tinygltf::Value(int(source.size()));
        e["byteLength"] = tinygltf::Value(int(stream.size()));
        e["byteStride"] = tinygltf::Value(int(stride));
        e["count"] = tinygltf::Value(int(count));
        e["mode"] = tinygltf::Value(mode);
        if (filter != "NONE") e["filter"] = tinygltf::Value(filter);
        source.insert(source.end(), stream.begin(), stream.end());
        while (source.size() % 4) source.push_back(0);

        tinygltf::BufferView view;
        view.buffer = 1;
        view.byteOffset = end_;
        view.byteLength = count * stride;
        if (mode == "ATTRIBUTES") view.byteStride = stride;
        view.extensions[extension] = tinygltf::Value(e);
        end_ += (view.byteLength + 3) / 4 * 4;
        model.bufferViews.push_back(view);
        return int(model.bufferViews.size()) - 1;
    }

    /// A field of view `v`'s extension object, to break it.
    tinygltf::Value& field(int v, const std::string& key) {
        tinygltf::Value& e = model.bufferViews[std::size_t(v)].extensions[extension];
        return e.Get<tinygltf::Value::Object>()[key];
    }

    void decode() {
        model.buffers[1].data.assign(1, 0);
        gltf::decode_meshopt("test.gltf", model, {{1, end_, extension}});
    }

    /// View v's decoded bytes.
    Bytes bytes(int v) const {
        const tinygltf::BufferView& view = model.bufferViews[std::size_t(v)];
        const Bytes& b = model.buffers[std::size_t(view.buffer)].data;
        return {b.begin() + std::ptrdiff_t(view.byteOffset),
                b.begin() + std::ptrdiff_t(view.byteOffset + view.byteLength)};
    }

    /// The message decode() throws ("(decoded)" when it does not).
    std::string error() {
        try {
            decode();
        } catch (const Error& e) {
            return e.what();
        }
        return "(decoded)";
    }

  private:
    uint64_t end_ = 0;
};

/// A deterministic mesh-like vertex stream: 300 vertices of 3 floats and 1 packed colour.
Bytes sample_vertices() {
    std::vector<float> v;
    for (int i = 0; i < 300; ++i) {
        v.insert(v.end(),
                 {std::sin(0.1f * float(i)), float(i % 17) * 0.25f, -1.0f + 0.01f * float(i)});
        uint32_t colour = 0x01020304u * uint32_t(i % 7);
        float packed;
        std::memcpy(&packed, &colour, 4);
        v.push_back(packed);
    }
    return as_bytes(v);
}

/// A 10 x 10 grid's 162 triangles.
std::vector<unsigned> grid_triangles() {
    std::vector<unsigned> t;
    for (unsigned y = 0; y < 9; ++y)
        for (unsigned x = 0; x < 9; ++x) {
            const unsigned a = y * 10 + x;
            t.insert(t.end(), {a, a + 1, a + 10, a + 1, a + 11, a + 10});
        }
    return t;
}

template <class T>
std::vector<T> narrowed(const std::vector<unsigned>& v) {
    return std::vector<T>(v.begin(), v.end());
}

TEST(GltfMeshopt, AttributesDecodeExactly) {
    CompressedModel m;
    const Bytes vertices = sample_vertices();
    const int v = m.add(encode_vertices(vertices, 16), "ATTRIBUTES", 300, 16);
    m.decode();
    EXPECT_EQ(m.bytes(v), vertices);
}

TEST(GltfMeshopt, TrianglesDecodeToTheirIndicesIn16And32Bits) {
    CompressedModel m;
    const std::vector<unsigned> t = grid_triangles();
    const int v16 = m.add(encode_triangles(t, 100), "TRIANGLES", t.size(), 2);
    const int v32 = m.add(encode_triangles(t, 100), "TRIANGLES", t.size(), 4);
    m.decode();
    // The codec may rotate a triangle's corners, never change its winding or its vertices.
    const std::vector<uint16_t> expected16 = narrowed<uint16_t>(t);
    const Bytes b16 = m.bytes(v16), b32 = m.bytes(v32);
    std::vector<uint16_t> got16(t.size());
    std::vector<uint32_t> got32(t.size());
    std::memcpy(got16.data(), b16.data(), b16.size());
    std::memcpy(got32.data(), b32.data(), b32.size());
    for (std::size_t i = 0; i < t.size(); i += 3) {
        const glm::uvec3 want(t[i], t[i + 1], t[i + 2]);
        EXPECT_TRUE(same_cycle(glm::uvec3(got16[i], got16[i + 1], got16[i + 2]), want)) << i;
        EXPECT_TRUE(same_cycle(glm::uvec3(got32[i], got32[i + 1], got32[i + 2]), want)) << i;
    }
}

TEST(GltfMeshopt, IndexSequencesDecodeExactly) {
    CompressedModel m;
    std::vector<unsigned> strip;
    for (unsigned i = 0; i < 500; ++i) strip.push_back(i % 2 ? i * 3 : 70000 - i);
    const int v32 = m.add(encode_sequence(strip, 70001), "INDICES", strip.size(), 4);
    std::vector<unsigned> small(strip.begin(), strip.begin() + 100);
    for (unsigned& i : small) i %= 60000;
    const int v16 = m.add(encode_sequence(small, 60000), "INDICES", small.size(), 2);
    m.decode();
    EXPECT_EQ(m.bytes(v32), as_bytes(narrowed<uint32_t>(strip)));
    EXPECT_EQ(m.bytes(v16), as_bytes(narrowed<uint16_t>(small)));
}

/// Unit vectors spread over the sphere, 4 floats each (w = 1).
std::vector<float> unit_vectors(int n) {
    std::vector<float> v;
    for (int i = 0; i < n; ++i) {
        const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(n), r = std::sqrt(1 - z * z);
        const float phi = 2.39996f * float(i);
        v.insert(v.end(), {r * std::cos(phi), r * std::sin(phi), z, 1.0f});
    }
    return v;
}

TEST(GltfMeshopt, OctahedralFilterGivesUnitNormalsIn8And16Bits) {
    const int n = 200;
    const std::vector<float> normals = unit_vectors(n);
    CompressedModel m;
    Bytes oct8(std::size_t(n) * 4), oct16(std::size_t(n) * 8);
    meshopt_encodeFilterOct(oct8.data(), n, 4, 8, normals.data());
    meshopt_encodeFilterOct(oct16.data(), n, 8, 16, normals.data());
    const int v8 = m.add(encode_vertices(oct8, 4), "ATTRIBUTES", n, 4, "OCTAHEDRAL");
    const int v16 = m.add(encode_vertices(oct16, 8), "ATTRIBUTES", n, 8, "OCTAHEDRAL");
    m.decode();
    const Bytes b8 = m.bytes(v8), b16 = m.bytes(v16);
    for (int i = 0; i < n; ++i) {
        const glm::vec3 want = glm::make_vec3(&normals[std::size_t(i) * 4]);
        const auto* c8 = reinterpret_cast<const int8_t*>(b8.data()) + i * 4;
        const auto* c16 = reinterpret_cast<const int16_t*>(b16.data()) + i * 4;
        const glm::vec3 got8 = glm::vec3(c8[0], c8[1], c8[2]) / 127.0f;
        const glm::vec3 got16 = glm::vec3(c16[0], c16[1], c16[2]) / 32767.0f;
        EXPECT_TRUE(near(got8, want, 0.03f)) << i;
        EXPECT_TRUE(near(got16, want, 2e-4f)) << i;
    }
}

TEST(GltfMeshopt, QuaternionFilterGivesUnitQuaternions) {
    const int n = 100;
    std::vector<float> quats;
    for (int i = 0; i < n; ++i) {
        const glm::vec4 q = glm::normalize(
            glm::vec4(std::sin(0.3f * float(i)), 0.5f, std::cos(0.7f * float(i)), -0.25f));
        quats.insert(quats.end(), {q.x, q.y, q.z, q.w});
    }
    CompressedModel m;
    Bytes filtered(std::size_t(n) * 8);
    meshopt_encodeFilterQuat(filtered.data(), n, 8, 12, quats.data());
    const int v = m.add(encode_vertices(filtered, 8), "ATTRIBUTES", n, 8, "QUATERNION");
    m.decode();
    const Bytes b = m.bytes(v);
    for (int i = 0; i < n; ++i) {
        const auto* c = reinterpret_cast<const int16_t*>(b.data()) + i * 4;
        const glm::vec4 got = glm::vec4(c[0], c[1], c[2], c[3]) / 32767.0f;
        const glm::vec4 want = glm::make_vec4(&quats[std::size_t(i) * 4]);
        // q and -q are the same rotation.
        EXPECT_GT(std::abs(glm::dot(got, want)), 0.9995f) << i;
    }
}

TEST(GltfMeshopt, ExponentialFilterGivesTheFloats) {
    const int n = 120;
    std::vector<float> values;
    for (int i = 0; i < n; ++i)
        values.insert(values.end(), {1e-3f * float(i * i), -37.5f + float(i)});
    CompressedModel m;
    Bytes filtered(std::size_t(n) * 8);
    meshopt_encodeFilterExp(filtered.data(), n, 8, 20, values.data());
    const int v = m.add(encode_vertices(filtered, 8), "ATTRIBUTES", n, 8, "EXPONENTIAL");
    m.decode();
    const Bytes b = m.bytes(v);
    // meshoptimizer 0.18 shares one exponent per vertex: each value is exact to 20 bits of
    // the larger of its vertex's two.
    for (std::size_t i = 0; i < values.size(); ++i) {
        float got;
        std::memcpy(&got, b.data() + i * 4, 4);
        const std::size_t first = i / 2 * 2;
        const float scale = std::max(std::abs(values[first]), std::abs(values[first + 1]));
        EXPECT_NEAR(got, values[i], scale * std::ldexp(1.0f, -19)) << i;
    }
}

TEST(GltfMeshopt, KhrExtensionDecodesVersion0StreamsAlike) {
    CompressedModel m;
    m.extension = "KHR_meshopt_compression";
    const Bytes vertices = sample_vertices();
    const int v = m.add(encode_vertices(vertices, 16), "ATTRIBUTES", 300, 16);
    m.decode();
    EXPECT_EQ(m.bytes(v), vertices);
}

// --- Bad input: each a one-line error naming the view, before anything is decoded ---------------

/// A model with one good ATTRIBUTES view (view 0) and one TRIANGLES view (view 1).
CompressedModel good_model() {
    CompressedModel m;
    m.add(encode_vertices(sample_vertices(), 16), "ATTRIBUTES", 300, 16);
    const std::vector<unsigned> t = grid_triangles();
    m.add(encode_triangles(t, 100), "TRIANGLES", t.size(), 2);
    return m;
}

void expect_error(CompressedModel& m, const std::string& phrase) {
    const std::string msg = m.error();
    EXPECT_EQ(msg.rfind("test.gltf: bufferView ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(contains(msg, phrase)) << "expected '" << phrase << "' in: " << msg;
}

TEST(GltfMeshoptBadInput, FieldsThatBreakTheRules) {
    struct Case {
        const char* what;
        int view;
        const char* key;
        tinygltf::Value value;
        const char* phrase;
    };
    const std::vector<Case> cases = {
        {"unknown mode", 0, "mode", tinygltf::Value(std::string("STRIPS")),
         "bufferView 0: EXT_meshopt_compression: mode 'STRIPS' is not ATTRIBUTES, TRIANGLES or "
         "INDICES"},
        {"unknown filter", 0, "filter", tinygltf::Value(std::string("LINEAR")),
         "filter 'LINEAR' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL"},
        {"COLOR is KHR's alone", 0, "filter", tinygltf::Value(std::string("COLOR")),
         "filter 'COLOR' is not NONE"},
        {"stride not a multiple of 4", 0, "byteStride", tinygltf::Value(6),
         "byteStride 6 must be a multiple of 4 from 4 to 256 for ATTRIBUTES"},
        {"index stride", 1, "byteStride", tinygltf::Value(3), "byteStride 3 must be 2 or 4"},
        {"triangle count", 1, "count", tinygltf::Value(100), "count 100 is not a multiple of 3"},
        {"filter on indices", 1, "filter", tinygltf::Value(std::string("OCTAHEDRAL")),
         "a filter needs mode ATTRIBUTES"},
        {"octahedral stride", 0, "filter", tinygltf::Value(std::string("OCTAHEDRAL")),
         "byteStride 16 must be 4 or 8 for OCTAHEDRAL"},
        {"quaternion stride", 0, "filter", tinygltf::Value(std::string("QUATERNION")),
         "byteStride 16 must be 8 for QUATERNION"},
        {"count too large for the view", 0, "count", tinygltf::Value(301),
         "count 301 x byteStride 16 = 4816 bytes, more than the bufferView's byteLength 4800"},
        {"fractional count", 0, "count", tinygltf::Value(2.5),
         "count is not a non-negative integer"},
        {"negative offset", 0, "byteOffset", tinygltf::Value(-4),
         "byteOffset is not a non-negative integer"},
        {"source past its buffer", 1, "byteOffset", tinygltf::Value(1 << 20),
         "run past the end of buffer 0"},
        {"source buffer missing", 0, "buffer", tinygltf::Value(7), "buffer 7 does not exist"},
        {"source is the fallback", 0, "buffer", tinygltf::Value(1),
         "buffer 1 is a fallback buffer, with no compressed data in it"},
        {"mode not a string", 0, "mode", tinygltf::Value(3), "mode is not a string"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        CompressedModel m = good_model();
        m.field(c.view, c.key) = c.value;
        expect_error(m, c.phrase);
    }
}

TEST(GltfMeshoptBadInput, MissingFieldsAreNamed) {
    for (const char* key : {"buffer", "byteLength", "byteStride", "count", "mode"}) {
        SCOPED_TRACE(key);
        CompressedModel m = good_model();
        m.model.bufferViews[0].extensions[m.extension].Get<tinygltf::Value::Object>().erase(key);
        expect_error(m, std::string("bufferView 0: EXT_meshopt_compression: no ") + key);
    }
}

TEST(GltfMeshoptBadInput, KhrColorFilterNeedsANewerMeshoptimizer) {
    CompressedModel m;
    m.extension = "KHR_meshopt_compression";
    m.add(encode_vertices(sample_vertices(), 16), "ATTRIBUTES", 300, 16, "COLOR");
    expect_error(m, "KHR_meshopt_compression: filter COLOR needs meshoptimizer 0.23 or later");
}

TEST(GltfMeshoptBadInput, StreamsThatDoNotDecode) {
    {
        SCOPED_TRACE("truncated vertex stream");
        CompressedModel m;
        Bytes stream = encode_vertices(sample_vertices(), 16);
        stream.resize(stream.size() / 2);
        m.add(stream, "ATTRIBUTES", 300, 16);
        expect_error(m, "the ATTRIBUTES stream of " + std::to_string(stream.size()) +
                            " bytes does not decode to 300 x 16 bytes (corrupt or truncated)");
    }
    {
        SCOPED_TRACE("garbage index stream");
        CompressedModel m;
        m.add(Bytes(64, 0x5A), "TRIANGLES", 30, 4);
        expect_error(m, "the TRIANGLES stream of 64 bytes does not decode");
    }
    {
        SCOPED_TRACE("codec version 1");
        CompressedModel m;
        Bytes stream = encode_vertices(sample_vertices(), 16);
        stream[0] = 0xA1;
        m.add(stream, "ATTRIBUTES", 300, 16);
        expect_error(m, "the vertex stream is in codec version 1, which needs meshoptimizer 0.23");
    }
}

TEST(GltfMeshoptBadInput, TheFirstBrokenViewInFileOrderIsReported) {
    // Views decode in parallel; the message must not depend on which finishes first.
    CompressedModel m;
    for (int i = 0; i < 16; ++i) m.add(Bytes(64, 0x5A), "TRIANGLES", 30, 4);
    for (int run = 0; run < 5; ++run) {
        const std::string msg = m.error();
        EXPECT_EQ(msg.rfind("test.gltf: bufferView 0: ", 0), 0u) << msg;
    }
}

TEST(GltfMeshoptBadInput, AClaimTheStreamCannotHoldIsRefusedUnallocated) {
    // 4 GB claimed from a 40-byte stream: refused before any allocation (ASan would see it).
    CompressedModel m;
    const Bytes stream = encode_vertices(Bytes(16, 0), 16);
    m.add(stream, "ATTRIBUTES", 1, 16);
    m.field(0, "count") = tinygltf::Value(double(1u << 28));
    m.model.bufferViews[0].byteLength = uint64_t(1u << 28) * 16;
    expect_error(m, " compressed bytes cannot decode to the 4294967296 it claims");
}

TEST(GltfMeshoptBadInput, ViewsInTheFallbackBufferMustBeCompressedAndApart) {
    {
        SCOPED_TRACE("uncompressed view in a fallback buffer");
        CompressedModel m = good_model();
        m.model.bufferViews[1].extensions.clear();
        expect_error(m,
                     "bufferView 1 lies in buffer 1, a EXT_meshopt_compression fallback with no "
                     "data of its own, but is not compressed");
    }
    {
        SCOPED_TRACE("overlapping views");
        CompressedModel m = good_model();
        m.model.bufferViews[1].byteOffset = 16;
        expect_error(m, "overlaps another compressed bufferView in buffer 1");
    }
    {
        SCOPED_TRACE("bufferView stride differs");
        CompressedModel m = good_model();
        m.model.bufferViews[0].byteStride = 12;
        expect_error(m, "byteStride 16 differs from the bufferView's 12");
    }
}

// --- The JSON side: fallback buffers made readable to tinygltf -----------------------------------

TEST(GltfMeshopt, FallbackBuffersBecomeOneByteDataUris) {
    nlohmann::json doc = nlohmann::json::parse(R"({"buffers": [
        {"byteLength": 40},
        {"byteLength": 1916, "extensions": {"EXT_meshopt_compression": {"fallback": true}}},
        {"byteLength": 12, "extensions": {"KHR_meshopt_compression": {"fallback": true}}},
        {"byteLength": 8, "uri": "x.bin", "extensions": {"EXT_meshopt_compression": {}}}]})");
    const nlohmann::json before = doc;
    const std::vector<gltf::MeshoptFallback> f = gltf::stub_meshopt_fallbacks(doc);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].buffer, 1);
    EXPECT_EQ(f[0].byte_length, 1916u);
    EXPECT_EQ(f[0].extension, "EXT_meshopt_compression");
    EXPECT_EQ(f[1].buffer, 2);
    EXPECT_EQ(f[1].extension, "KHR_meshopt_compression");
    EXPECT_EQ(doc["buffers"][1]["byteLength"], 1);
    EXPECT_EQ(doc["buffers"][1]["uri"], "data:application/octet-stream;base64,AA==");
    EXPECT_EQ(doc["buffers"][0], before["buffers"][0]);
    EXPECT_EQ(doc["buffers"][3], before["buffers"][3]);
}

// --- Whole files ------------------------------------------------------------------------------

TEST(GltfMeshopt, GltfTransformOutputLoadsAsTheSceneItWasMadeFrom) {
    const Scene plain = multi_camera_scene();
    for (const char* name : {"meshopt_scene.glb", "meshopt_scene.gltf"}) {
        SCOPED_TRACE(name);
        const Scene m = load(name);
        // Positions are quantized to 14 bits over each mesh's bounds.
        expect_multi_camera_twin(m, 2e-3f);
        // Octahedral 8-bit normals: each within a few degrees of the original's at that place.
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            float best = 2.0f;
            for (std::size_t j = 0; j < plain.positions.size(); ++j)
                if (glm::length(m.positions[i] - plain.positions[j]) < 2e-3f)
                    best = std::min(best, 1.0f - glm::dot(m.normals[i], plain.normals[j]));
            EXPECT_LT(best, 0.005f) << "vertex " << i;
        }
    }
}

TEST(GltfMeshoptBadInput, AFallbackBufferTooShortForItsViews) {
    // meshopt_scene.glb with the fallback buffer's byteLength cut to 1228 bytes.
    expect_bad_input("meshopt_short_fallback.glb",
                     "bufferView 9: 528 bytes from byte 1116 run past the end of buffer 1 "
                     "(byteLength 1228)");
}

}  // namespace
}  // namespace glint
