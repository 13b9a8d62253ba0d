#include "scene/gltf_meshopt.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "base/error.h"
#include "base/parallel_for.h"
#include "scene/gltf_json.h"

namespace glint::gltf {
namespace {

constexpr std::array<const char*, 2> extensions = {"EXT_meshopt_compression",
                                                   "KHR_meshopt_compression"};

/// meshoptimizer's densest code stores an all-zero group of 16 bytes in 2 header bits, so no
/// stream decodes to more than 64 bytes per byte of it. A view may claim four times that (plus
/// a little for tiny streams) before its claim is refused unread: the bound on what a file can
/// make glint allocate.
constexpr uint64_t max_expansion = 256;
constexpr uint64_t expansion_slack = 4096;

/// The first byte of a vertex stream: 0xA0 | version. meshoptimizer 0.18 decodes version 0.
constexpr unsigned char vertex_codec_v1 = 0xA1;

enum class Mode { attributes, triangles, indices };
enum class Filter { none, octahedral, quaternion, exponential };

/// One compressed view, checked and ready to decode.
struct CompressedView {
    int view = -1;
    std::string where;
    const unsigned char* source = nullptr;
    uint64_t source_length = 0;
    int target_buffer = -1;
    uint64_t target_offset = 0;
    uint64_t count = 0, stride = 0;
    Mode mode = Mode::attributes;
    Filter filter = Filter::none;
};

const char* mode_name(Mode m) {
    return m == Mode::attributes ? "ATTRIBUTES" : m == Mode::triangles ? "TRIANGLES" : "INDICES";
}

/// A non-negative integer field of the extension's object; `fallback` when absent, if given.
uint64_t unsigned_field(const tinygltf::Value& e, const char* key, const std::string& where,
                        std::optional<uint64_t> fallback = std::nullopt) {
    if (!e.Has(key)) {
        if (fallback) return *fallback;
        throw Error(where + ": no " + key);
    }
    // Up to 2^53, where doubles stop holding every integer.
    const std::optional<std::size_t> value = index_below(e.Get(key), 0x1p53);
    if (!value) throw Error(where + ": " + key + " is not a non-negative integer");
    return *value;
}

std::string string_field(const tinygltf::Value& e, const char* key, const std::string& where,
                         const char* fallback) {
    if (!e.Has(key)) {
        if (fallback) return fallback;
        throw Error(where + ": no " + key);
    }
    if (!e.Get(key).IsString()) throw Error(where + ": " + key + " is not a string");
    return e.Get(key).Get<std::string>();
}

Mode parse_mode(const std::string& s, const std::string& where) {
    if (s == "ATTRIBUTES") return Mode::attributes;
    if (s == "TRIANGLES") return Mode::triangles;
    if (s == "INDICES") return Mode::indices;
    throw Error(where + ": mode '" + s + "' is not ATTRIBUTES, TRIANGLES or INDICES");
}

Filter parse_filter(const std::string& s, const std::string& ext, const std::string& where) {
    if (s == "NONE") return Filter::none;
    if (s == "OCTAHEDRAL") return Filter::octahedral;
    if (s == "QUATERNION") return Filter::quaternion;
    if (s == "EXPONENTIAL") return Filter::exponential;
    if (s == "COLOR" && ext == "KHR_meshopt_compression")
        throw Error(where +
                    ": filter COLOR needs meshoptimizer 0.23 or later; Debian's 0.18 "
                    "cannot decode it");
    throw Error(where + ": filter '" + s + "' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
}

/// Checks the stride against what the mode and filter allow (meshoptimizer only asserts them).
void check_stride(const CompressedView& c) {
    const uint64_t s = c.stride;
    auto fail = [&](const std::string& rule) {
        throw Error(c.where + ": byteStride " + std::to_string(s) + " " + rule);
    };
    if (c.mode == Mode::attributes && (s == 0 || s > 256 || s % 4 != 0))
        fail("must be a multiple of 4 from 4 to 256 for ATTRIBUTES");
    if (c.mode != Mode::attributes && s != 2 && s != 4)
        fail(std::string("must be 2 or 4 for ") + mode_name(c.mode));
    if (c.mode == Mode::triangles && c.count % 3 != 0)
        throw Error(c.where + ": count " + std::to_string(c.count) +
                    " is not a multiple of 3 for TRIANGLES");
    if (c.filter != Filter::none && c.mode != Mode::attributes)
        throw Error(c.where + ": a filter needs mode ATTRIBUTES");
    if (c.filter == Filter::octahedral && s != 4 && s != 8) fail("must be 4 or 8 for OCTAHEDRAL");
    if (c.filter == Filter::quaternion && s != 8) fail("must be 8 for QUATERNION");
}

/// Reads and checks view `v`'s extension object; its target is fallback buffer `fallback`.
CompressedView read_view(const std::string& name, const tinygltf::Model& model, int v,
                         const std::vector<const MeshoptFallback*>& fallback_of) {
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(v)];
    const MeshoptFallback& fallback = *fallback_of[std::size_t(view.buffer)];
    const char* ext = nullptr;
    for (const char* e : extensions)
        if (!ext && view.extensions.count(e)) ext = e;
    const std::string at = name + ": bufferView " + std::to_string(v);
    if (!ext)
        throw Error(at + " lies in buffer " + std::to_string(view.buffer) + ", a " +
                    fallback.extension +
                    " fallback with no data of its own, but is not compressed");
    CompressedView c;
    c.view = v;
    c.where = at + ": " + ext;
    const tinygltf::Value& e = view.extensions.at(ext);
    const uint64_t source_buffer = unsigned_field(e, "buffer", c.where);
    const uint64_t source_offset = unsigned_field(e, "byteOffset", c.where, 0);
    c.source_length = unsigned_field(e, "byteLength", c.where);
    c.stride = unsigned_field(e, "byteStride", c.where);
    c.count = unsigned_field(e, "count", c.where);
    c.mode = parse_mode(string_field(e, "mode", c.where, nullptr), c.where);
    c.filter = parse_filter(string_field(e, "filter", c.where, "NONE"), ext, c.where);
    check_stride(c);
    if (view.byteStride != 0 && view.byteStride != c.stride)
        throw Error(c.where + ": byteStride " + std::to_string(c.stride) +
                    " differs from the bufferView's " + std::to_string(view.byteStride));

    if (source_buffer >= model.buffers.size())
        throw Error(c.where + ": buffer " + std::to_string(source_buffer) + " does not exist");
    if (fallback_of[source_buffer])
        throw Error(c.where + ": buffer " + std::to_string(source_buffer) +
                    " is a fallback buffer, with no compressed data in it");
    const std::vector<unsigned char>& source = model.buffers[source_buffer].data;
    if (source_offset > source.size() || c.source_length > source.size() - source_offset)
        throw Error(c.where + ": " + std::to_string(c.source_length) + " bytes from byte " +
                    std::to_string(source_offset) + " run past the end of buffer " +
                    std::to_string(source_buffer) + " (" + std::to_string(source.size()) +
                    " bytes)");
    c.source = source.data() + source_offset;

    const uint64_t size = c.count * c.stride;  // stride <= 256 and count < 2^53: no overflow.
    if (size > view.byteLength)
        throw Error(c.where + ": count " + std::to_string(c.count) + " x byteStride " +
                    std::to_string(c.stride) + " = " + std::to_string(size) +
                    " bytes, more than the bufferView's byteLength " +
                    std::to_string(view.byteLength));
    if (size > max_expansion * c.source_length + expansion_slack)
        throw Error(c.where + ": " + std::to_string(c.source_length) +
                    " compressed bytes cannot decode to the " + std::to_string(size) +
                    " it claims");
    if (view.byteOffset > fallback.byte_length ||
        view.byteLength > fallback.byte_length - view.byteOffset)
        throw Error(at + ": " + std::to_string(view.byteLength) + " bytes from byte " +
                    std::to_string(view.byteOffset) + " run past the end of buffer " +
                    std::to_string(view.buffer) + " (byteLength " +
                    std::to_string(fallback.byte_length) + ")");
    c.target_buffer = view.buffer;
    c.target_offset = view.byteOffset;
    return c;
}

/// Decodes one view into `out` (count x stride bytes). Throws the view's Error on bad data.
void decode(const CompressedView& c, unsigned char* out) {
    if (c.count == 0) return;
    const std::size_t count = std::size_t(c.count), stride = std::size_t(c.stride);
    int rc = 0;
    switch (c.mode) {
        case Mode::attributes:
            if (c.source_length > 0 && c.source[0] == vertex_codec_v1)
                throw Error(c.where +
                            ": the vertex stream is in codec version 1, which needs "
                            "meshoptimizer 0.23 or later; Debian's 0.18 decodes version 0");
            rc = meshopt_decodeVertexBuffer(out, count, stride, c.source, c.source_length);
            break;
        case Mode::triangles:
            rc = meshopt_decodeIndexBuffer(out, count, stride, c.source, c.source_length);
            break;
        case Mode::indices:
            rc = meshopt_decodeIndexSequence(out, count, stride, c.source, c.source_length);
            break;
    }
    if (rc != 0)
        throw Error(c.where + ": the " + mode_name(c.mode) + " stream of " +
                    std::to_string(c.source_length) + " bytes does not decode to " +
                    std::to_string(c.count) + " x " + std::to_string(c.stride) +
                    " bytes (corrupt or truncated)");
    switch (c.filter) {
        case Filter::octahedral:
            meshopt_decodeFilterOct(out, count, stride);
            break;
        case Filter::quaternion:
            meshopt_decodeFilterQuat(out, count, stride);
            break;
        case Filter::exponential:
            meshopt_decodeFilterExp(out, count, stride);
            break;
        case Filter::none:
            break;
    }
}

}  // namespace

std::vector<MeshoptFallback> stub_meshopt_fallbacks(nlohmann::json& doc) {
    std::vector<MeshoptFallback> out;
    if (!doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array()) return out;
    nlohmann::json& buffers = doc["buffers"];
    for (std::size_t b = 0; b < buffers.size(); ++b) {
        nlohmann::json& buffer = buffers[b];
        if (!buffer.is_object() || !buffer.contains("extensions") ||
            !buffer["extensions"].is_object())
            continue;
        for (const char* ext : extensions) {
            const nlohmann::json& e = buffer["extensions"];
            if (!e.contains(ext) || !e[ext].is_object() || e[ext].value("fallback", false) != true)
                continue;
            const nlohmann::json& length = buffer.value("byteLength", nlohmann::json());
            // A bad byteLength is left for tinygltf to report.
            if (!length.is_number_unsigned()) break;
            out.push_back({int(b), length.get<uint64_t>(), ext});
            buffer["uri"] = "data:application/octet-stream;base64,AA==";
            buffer["byteLength"] = 1;
            break;
        }
    }
    return out;
}

void decode_meshopt(const std::string& name, tinygltf::Model& model,
                    const std::vector<MeshoptFallback>& fallbacks) {
    if (fallbacks.empty()) return;
    std::vector<const MeshoptFallback*> fallback_of(model.buffers.size(), nullptr);
    for (const MeshoptFallback& f : fallbacks)
        if (f.buffer >= 0 && std::size_t(f.buffer) < model.buffers.size())
            fallback_of[std::size_t(f.buffer)] = &f;

    std::vector<CompressedView> views;
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        const int buffer = model.bufferViews[v].buffer;
        if (buffer >= 0 && std::size_t(buffer) < model.buffers.size() &&
            fallback_of[std::size_t(buffer)])
            views.push_back(read_view(name, model, int(v), fallback_of));
    }

    // Each fallback buffer is as long as its views reach (never the length the file merely
    // claims), and views decode in parallel, so they must not overlap.
    std::vector<const CompressedView*> by_place;
    for (const CompressedView& c : views) by_place.push_back(&c);
    std::sort(by_place.begin(), by_place.end(), [](const auto* a, const auto* b) {
        return std::pair(a->target_buffer, a->target_offset) <
               std::pair(b->target_buffer, b->target_offset);
    });
    std::vector<uint64_t> needed(model.buffers.size(), 0);
    for (const CompressedView* place : by_place) {
        const CompressedView& c = *place;
        uint64_t& end = needed[std::size_t(c.target_buffer)];
        if (end > c.target_offset)
            throw Error(c.where + ": overlaps another compressed bufferView in buffer " +
                        std::to_string(c.target_buffer));
        // Sorted by offset and apart: the last view's end is the buffer's. read_view has checked
        // that the decoded bytes fit in the view.
        end = c.target_offset + model.bufferViews[std::size_t(c.view)].byteLength;
    }
    for (const MeshoptFallback& f : fallbacks)
        if (f.buffer >= 0 && std::size_t(f.buffer) < model.buffers.size())
            model.buffers[std::size_t(f.buffer)].data.assign(
                std::size_t(needed[std::size_t(f.buffer)]), 0);

    // Every view is tried, and the first failure in file order is reported, so the message does
    // not depend on which thread finished first.
    std::vector<std::string> errors(views.size());
    parallel_for_index(int(views.size()), hardware_threads(), [&](int i) {
        const CompressedView& c = views[std::size_t(i)];
        try {
            decode(c, model.buffers[std::size_t(c.target_buffer)].data.data() + c.target_offset);
        } catch (const Error& e) {
            errors[std::size_t(i)] = e.what();
        }
    });
    for (const std::string& e : errors)
        if (!e.empty()) throw Error(e);
}

}  // namespace glint::gltf
