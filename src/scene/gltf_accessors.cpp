#include "scene/gltf_accessors.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace glint::gltf {

const unsigned char* view_bytes(const Context& ctx, int index, uint64_t offset, uint64_t length,
                                const std::string& who) {
    const auto& model = ctx.model;
    if (index < 0 || std::size_t(index) >= model.bufferViews.size())
        ctx.fail(who + ": bufferView " + std::to_string(index) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[index];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        ctx.fail(who + ": bufferView " + std::to_string(index) + " names buffer " +
                 std::to_string(view.buffer) + ", which does not exist");
    const tinygltf::Buffer& buffer = model.buffers[view.buffer];
    // Bounds are tested as "a > n || b > n - a", not "a + b > n": JSON allows offsets near
    // 2^64, and the sum would wrap around to a small number.
    const uint64_t size = buffer.data.size();
    if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
        ctx.fail(who + ": bufferView " + std::to_string(index) + " (bytes " +
                 std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
                 ") runs past the end of buffer " + std::to_string(view.buffer) + " (" +
                 std::to_string(buffer.data.size()) + " bytes)");
    if (offset > view.byteLength || length > view.byteLength - offset) {
        const std::string end = offset + length >= offset
                                    ? std::to_string(offset + length)
                                    : std::to_string(offset) + " + " + std::to_string(length);
        ctx.fail(who + ": needs bytes " + std::to_string(offset) + " to " + end +
                 " of bufferView " + std::to_string(index) + ", which has " +
                 std::to_string(view.byteLength));
    }
    return buffer.data.data() + view.byteOffset + offset;
}

std::span<const unsigned char> whole_view(const Context& ctx, int index, const std::string& who) {
    if (index < 0 || std::size_t(index) >= ctx.model.bufferViews.size())
        ctx.fail(who + ": bufferView " + std::to_string(index) + " does not exist");
    const uint64_t length = ctx.model.bufferViews[index].byteLength;
    return {view_bytes(ctx, index, 0, length, who), std::size_t(length)};
}

namespace {

// Element counts above this are refused before allocating: 2^28 vertices is far beyond any
// real asset and keeps a corrupt count from exhausting memory.
constexpr uint64_t max_elements = uint64_t(1) << 28;
// Without a bufferView an accessor is zeros (glTF 3.6.2.3) that no byte of the file backs, so a
// few bytes of JSON could ask for gigabytes. glint reads accessors only as a primitive's
// attributes and indices, where such zeros are at most the base of a small sparse edit.
constexpr uint64_t max_zero_elements = uint64_t(1) << 20;
constexpr uint64_t max_stride = 1 << 16;

std::string accessor_name(int index) {
    return "accessor " + std::to_string(index);
}

std::string type_name(int components) {
    switch (components) {
        case 1:
            return "SCALAR";
        case 2:
            return "VEC2";
        case 3:
            return "VEC3";
        case 4:
            return "VEC4";
        case 9:
            return "MAT3";
        case 16:
            return "MAT4";
        default:
            return "an unknown type";
    }
}

/// Packs accessor `index` into count x element_size contiguous bytes, resolving stride and
/// sparse substitution, so that decoding below never sees a stride or a buffer bound.
std::vector<unsigned char> packed_bytes(const Context& ctx, int index, std::size_t& count,
                                        int& components, int& component_type) {
    const auto& model = ctx.model;
    const std::string who = accessor_name(index);
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        ctx.fail(who + " does not exist");
    const tinygltf::Accessor& acc = model.accessors[index];
    components = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
    const int comp_size = tinygltf::GetComponentSizeInBytes(uint32_t(acc.componentType));
    if (components <= 0 || comp_size <= 0) ctx.fail(who + ": unknown type or componentType");
    component_type = acc.componentType;
    if (acc.count > max_elements)
        ctx.fail(who + ": count " + std::to_string(acc.count) + " is absurd");
    if (acc.bufferView < 0 && acc.count > max_zero_elements)
        ctx.fail(who + ": count " + std::to_string(acc.count) + " without a bufferView is absurd");
    count = acc.count;
    const uint64_t elem = uint64_t(components) * comp_size;

    // The source bytes are checked before anything is allocated, so that a count the buffer
    // cannot back costs no memory.
    const unsigned char* src = nullptr;
    uint64_t stride = elem;
    if (acc.bufferView >= 0 && count > 0) {
        if (std::size_t(acc.bufferView) >= model.bufferViews.size())
            ctx.fail(who + ": bufferView " + std::to_string(acc.bufferView) + " does not exist");
        const tinygltf::BufferView& view = model.bufferViews[acc.bufferView];
        if (view.byteStride) stride = view.byteStride;
        if (stride < elem)
            ctx.fail(who + ": byteStride " + std::to_string(view.byteStride) +
                     " is smaller than its element size " + std::to_string(elem));
        if (stride > max_stride)
            ctx.fail(who + ": byteStride " + std::to_string(stride) + " is absurd");
        const uint64_t span = (count - 1) * stride + elem;
        src = view_bytes(ctx, acc.bufferView, acc.byteOffset, span, who);
    }
    std::vector<unsigned char> out(count * elem, 0);  // No bufferView: all zeros (glTF 3.6.2.3).
    if (src)
        for (std::size_t i = 0; i < count; ++i) std::memcpy(&out[i * elem], src + i * stride, elem);

    if (acc.sparse.isSparse) {
        const auto& sp = acc.sparse;
        if (sp.count < 0 || uint64_t(sp.count) > count)
            ctx.fail(who + ": sparse count " + std::to_string(sp.count) + " exceeds count " +
                     std::to_string(count));
        const int isize = tinygltf::GetComponentSizeInBytes(uint32_t(sp.indices.componentType));
        if (isize != 1 && isize != 2 && isize != 4)
            ctx.fail(who + ": sparse indices must be unsigned byte, short or int");
        const unsigned char* idx = view_bytes(ctx, sp.indices.bufferView, sp.indices.byteOffset,
                                              uint64_t(sp.count) * isize, who + " sparse indices");
        const unsigned char* val = view_bytes(ctx, sp.values.bufferView, sp.values.byteOffset,
                                              uint64_t(sp.count) * elem, who + " sparse values");
        for (int i = 0; i < sp.count; ++i) {
            uint32_t target = 0;
            if (isize == 1)
                target = idx[i];
            else if (isize == 2) {
                uint16_t t;
                std::memcpy(&t, idx + 2 * i, 2);
                target = t;
            } else
                std::memcpy(&target, idx + 4 * i, 4);
            if (target >= count)
                ctx.fail(who + ": sparse index " + std::to_string(target) + " exceeds count " +
                         std::to_string(count));
            std::memcpy(&out[target * elem], val + i * elem, elem);
        }
    }
    return out;
}

/// One component as float; normalised integers map to [0, 1] or [-1, 1] as glTF 3.11 defines.
float decode(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? *p / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const float c = float(int8_t(*p));
            return normalized ? std::max(c / 127.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t s;
            std::memcpy(&s, p, 2);
            return normalized ? s / 65535.0f : float(s);
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t s;
            std::memcpy(&s, p, 2);
            return normalized ? std::max(s / 32767.0f, -1.0f) : float(s);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t u;
            std::memcpy(&u, p, 4);
            return normalized ? float(double(u) / 4294967295.0) : float(u);
        }
        default:
            return 0.0f;
    }
}

}  // namespace

std::vector<float> read_floats(const Context& ctx, int index, int components, int alt_components,
                               int* components_read) {
    std::size_t count = 0;
    int comps = 0, type = 0;
    const std::vector<unsigned char> bytes = packed_bytes(ctx, index, count, comps, type);
    if (comps != components && (alt_components == 0 || comps != alt_components))
        ctx.fail(accessor_name(index) + ": expected " + type_name(components) +
                 (alt_components ? " or " + type_name(alt_components) : "") + ", found " +
                 type_name(comps));
    if (type == TINYGLTF_COMPONENT_TYPE_DOUBLE)
        ctx.fail(accessor_name(index) + ": componentType double is not valid glTF");
    if (components_read) *components_read = comps;
    const bool normalized = ctx.model.accessors[index].normalized;
    const int comp_size = tinygltf::GetComponentSizeInBytes(uint32_t(type));
    std::vector<float> out(count * comps);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = decode(&bytes[i * comp_size], type, normalized);
    return out;
}

std::vector<uint32_t> read_indices(const Context& ctx, int index) {
    std::size_t count = 0;
    int comps = 0, type = 0;
    const std::vector<unsigned char> bytes = packed_bytes(ctx, index, count, comps, type);
    if (comps != 1) ctx.fail(accessor_name(index) + ": indices must be SCALAR");
    std::vector<uint32_t> out(count);
    for (std::size_t i = 0; i < count; ++i) {
        switch (type) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                out[i] = bytes[i];
                break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t s;
                std::memcpy(&s, &bytes[2 * i], 2);
                out[i] = s;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
                std::memcpy(&out[i], &bytes[4 * i], 4);
                break;
            default:
                ctx.fail(accessor_name(index) + ": indices must be unsigned byte, short or int");
        }
    }
    return out;
}

}  // namespace glint::gltf
