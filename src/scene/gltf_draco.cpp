#include "scene/gltf_draco.h"

#include <draco/compression/decode.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/parallel_for.h"

namespace glint::gltf {
namespace {

constexpr const char* extension = "KHR_draco_mesh_compression";

/// Appends `bytes` to the model as a buffer of its own with one view, and returns the view.
int add_view(tinygltf::Model& model, std::vector<unsigned char> bytes) {
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes);
    tinygltf::BufferView view;
    view.buffer = int(model.buffers.size());
    view.byteLength = buffer.data.size();
    model.buffers.push_back(std::move(buffer));
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size()) - 1;
}

/// A decoded attribute's values in the accessor's component type, tightly packed.
template <class T>
std::vector<unsigned char> convert(const draco::PointAttribute& a, uint32_t points,
                                   int components) {
    std::vector<unsigned char> bytes(std::size_t(points) * std::size_t(components) * sizeof(T));
    std::vector<T> value(static_cast<std::size_t>(components));
    for (uint32_t i = 0; i < points; ++i) {
        a.ConvertValue<T>(a.mapped_index(draco::PointIndex(i)), int8_t(components), value.data());
        std::memcpy(bytes.data() + std::size_t(i) * components * sizeof(T), value.data(),
                    std::size_t(components) * sizeof(T));
    }
    return bytes;
}

std::vector<unsigned char> attribute_bytes(const draco::PointAttribute& a, uint32_t points,
                                           int components, int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return convert<float>(a, points, components);
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return convert<int8_t>(a, points, components);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return convert<uint8_t>(a, points, components);
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return convert<int16_t>(a, points, components);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return convert<uint16_t>(a, points, components);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return convert<uint32_t>(a, points, components);
    }
    return {};
}

/// Float values outside the accessor's declared min/max (beyond rounding) mean a decoder and an
/// encoder that disagree: refused rather than rendered.
void check_bounds(const tinygltf::Accessor& acc, const std::vector<unsigned char>& bytes,
                  int components, const std::string& where) {
    if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) return;
    if (acc.minValues.size() != std::size_t(components) ||
        acc.maxValues.size() != std::size_t(components))
        return;
    const auto* v = reinterpret_cast<const float*>(bytes.data());
    const std::size_t n = bytes.size() / sizeof(float);
    for (std::size_t i = 0; i < n; ++i) {
        const int c = int(i % std::size_t(components));
        const double lo = acc.minValues[std::size_t(c)], hi = acc.maxValues[std::size_t(c)];
        const double slack = 1e-3 * (hi - lo) + 1e-6 * std::max(std::abs(lo), std::abs(hi));
        if (!(v[i] >= lo - slack && v[i] <= hi + slack))
            throw Error(where + ": decoded value " + std::to_string(v[i]) +
                        " lies outside the accessor's min " + std::to_string(lo) + " / max " +
                        std::to_string(hi));
    }
}

/// The Draco geometry in `bytes`: a point cloud, or a mesh (returned as its base class).
std::unique_ptr<draco::PointCloud> decode_geometry(const unsigned char* bytes, std::size_t size,
                                                   bool point_cloud, const std::string& where) {
    draco::DecoderBuffer input;
    input.Init(reinterpret_cast<const char*>(bytes), size);
    draco::Decoder decoder;
    auto fail = [&](const draco::Status& status) {
        return Error(where + ": cannot decode: " + std::string(status.error_msg()));
    };
    if (point_cloud) {
        auto decoded = decoder.DecodePointCloudFromBuffer(&input);
        if (!decoded.ok()) throw fail(decoded.status());
        return std::move(decoded).value();
    }
    auto decoded = decoder.DecodeMeshFromBuffer(&input);
    if (!decoded.ok()) throw fail(decoded.status());
    return std::move(decoded).value();
}

/// One compressed primitive: where its Draco data lies, and (once decoded) its geometry.
struct DracoPrimitive {
    std::size_t mesh = 0, primitive = 0;
    std::string where;  ///< "<file>: mesh M primitive P: KHR_draco_mesh_compression".
    const unsigned char* data = nullptr;
    std::size_t size = 0;
    bool point_cloud = false;  ///< A POINTS primitive is a Draco point cloud, with no faces.
    std::unique_ptr<draco::PointCloud> geometry;
};

/// Points the primitive's accessors at new buffers holding its decoded geometry, in the
/// component types they declare, and restores its indices accessor from `hidden`.
void apply_decoded(tinygltf::Model& model, const DracoPrimitive& d,
                   const std::vector<DracoIndices>& hidden) {
    const std::unique_ptr<draco::PointCloud>& geometry = d.geometry;
    const std::string& where = d.where;
    const bool point_cloud = d.point_cloud;
    const std::size_t m = d.mesh, p = d.primitive;
    tinygltf::Primitive& prim = model.meshes[m].primitives[p];
    const tinygltf::Value& e = prim.extensions.at(extension);
    const uint32_t points = geometry->num_points();

    const tinygltf::Value& attributes = e.Get("attributes");
    if (!attributes.IsObject()) throw Error(where + ": no attributes");
    for (const std::string& key : attributes.Keys()) {
        const auto target = prim.attributes.find(key);
        if (target == prim.attributes.end())
            throw Error(where + ": attribute " + key + " is not one of the primitive's");
        const int acc_index = target->second;
        if (acc_index < 0 || std::size_t(acc_index) >= model.accessors.size())
            throw Error(where + ": attribute " + key + ": accessor " + std::to_string(acc_index) +
                        " does not exist");
        tinygltf::Accessor& acc = model.accessors[std::size_t(acc_index)];
        const draco::PointAttribute* a =
            geometry->GetAttributeByUniqueId(uint32_t(attributes.Get(key).GetNumberAsInt()));
        if (!a) throw Error(where + ": attribute " + key + ": no such id in the Draco data");
        const int components = tinygltf::GetNumComponentsInType(uint32_t(acc.type));
        if (components <= 0 || a->num_components() < components)
            throw Error(where + ": attribute " + key + " has " +
                        std::to_string(a->num_components()) + " components, accessor " +
                        std::to_string(acc_index) + " expects " + std::to_string(components));
        if (acc.count != points)
            throw Error(where + ": decoded " + std::to_string(points) + " points, but accessor " +
                        std::to_string(acc_index) + " (" + key + ") declares " +
                        std::to_string(acc.count));
        std::vector<unsigned char> bytes =
            attribute_bytes(*a, points, components, acc.componentType);
        if (bytes.empty())
            throw Error(where + ": attribute " + key + ": component type " +
                        std::to_string(acc.componentType) + " cannot hold Draco data");
        check_bounds(
            acc, bytes, components,
            where + ": attribute " + key + " (accessor " + std::to_string(acc_index) + ")");
        acc.bufferView = add_view(model, std::move(bytes));
        acc.byteOffset = 0;
        acc.sparse = {};
    }

    const auto h = std::find_if(hidden.begin(), hidden.end(), [&](const DracoIndices& x) {
        return x.mesh == int(m) && x.primitive == int(p);
    });
    if (point_cloud) {
        if (h != hidden.end())
            throw Error(where + ": a Draco point cloud has no indices for accessor " +
                        std::to_string(h->accessor));
        return;
    }
    const draco::Mesh& faces = static_cast<const draco::Mesh&>(*geometry);
    if (h == hidden.end()) {
        if (faces.num_faces() * 3 != points)
            throw Error(where + ": the primitive has no indices, but the Draco data has " +
                        std::to_string(faces.num_faces()) + " faces over " +
                        std::to_string(points) + " points");
        return;  // Non-indexed: the points are the triangles' corners in order.
    }
    if (h->accessor < 0 || std::size_t(h->accessor) >= model.accessors.size())
        throw Error(where + ": indices accessor " + std::to_string(h->accessor) +
                    " does not exist");
    tinygltf::Accessor& indices = model.accessors[std::size_t(h->accessor)];
    const std::size_t count = std::size_t(faces.num_faces()) * 3;
    if (indices.count != count)
        throw Error(where + ": decoded " + std::to_string(faces.num_faces()) +
                    " triangles, but indices accessor " + std::to_string(h->accessor) +
                    " declares " + std::to_string(indices.count) + " indices");
    std::vector<unsigned char> bytes(count * sizeof(uint32_t));
    for (uint32_t f = 0; f < faces.num_faces(); ++f) {
        const draco::Mesh::Face& face = faces.face(draco::FaceIndex(f));
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = face[k].value();
            std::memcpy(bytes.data() + (std::size_t(f) * 3 + std::size_t(k)) * 4, &v, 4);
        }
    }
    indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    indices.bufferView = add_view(model, std::move(bytes));
    indices.byteOffset = 0;
    prim.indices = h->accessor;
}

}  // namespace

std::vector<DracoIndices> hide_draco_indices(nlohmann::json& j) {
    std::vector<DracoIndices> hidden;
    if (!j.is_object() || !j.contains("meshes") || !j["meshes"].is_array()) return hidden;
    for (std::size_t m = 0; m < j["meshes"].size(); ++m) {
        nlohmann::json& mesh = j["meshes"][m];
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array())
            continue;
        for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
            nlohmann::json& prim = mesh["primitives"][p];
            if (!prim.is_object() || !prim.contains("extensions") ||
                !prim["extensions"].is_object() || !prim["extensions"].contains(extension) ||
                !prim.contains("indices") || !prim["indices"].is_number_integer())
                continue;
            hidden.push_back({int(m), int(p), prim["indices"].get<int>()});
            prim.erase("indices");
        }
    }
    return hidden;
}

void decode_draco(const std::string& name, tinygltf::Model& model,
                  const std::vector<DracoIndices>& hidden) {
    std::vector<DracoPrimitive> compressed;
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            const tinygltf::Primitive& prim = model.meshes[m].primitives[p];
            const auto ext = prim.extensions.find(extension);
            if (ext == prim.extensions.end()) continue;
            const std::string where = name + ": mesh " + std::to_string(m) + " primitive " +
                                      std::to_string(p) + ": " + extension;
            const tinygltf::Value& view_value = ext->second.Get("bufferView");
            if (!view_value.IsInt()) throw Error(where + ": no bufferView");
            const int view = view_value.GetNumberAsInt();
            if (view < 0 || std::size_t(view) >= model.bufferViews.size())
                throw Error(where + ": bufferView " + std::to_string(view) + " does not exist");
            const tinygltf::BufferView& bv = model.bufferViews[std::size_t(view)];
            if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size() ||
                bv.byteOffset + bv.byteLength > model.buffers[std::size_t(bv.buffer)].data.size())
                throw Error(where + ": bufferView " + std::to_string(view) +
                            " reaches past its buffer");
            DracoPrimitive d;
            d.mesh = m;
            d.primitive = p;
            d.where = where;
            d.data = model.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset;
            d.size = bv.byteLength;
            d.point_cloud = prim.mode == TINYGLTF_MODE_POINTS;
            compressed.push_back(std::move(d));
        }

    // Decoding is most of a Draco file's load time, and primitives decode independently: in
    // parallel, with the first failure in file order reported whichever thread meets it.
    std::vector<std::string> errors(compressed.size());
    parallel_for_index(int(compressed.size()), hardware_threads(), [&](int i) {
        DracoPrimitive& d = compressed[std::size_t(i)];
        try {
            d.geometry = decode_geometry(d.data, d.size, d.point_cloud, d.where);
        } catch (const Error& e) {
            errors[std::size_t(i)] = e.what();
        }
    });
    for (const std::string& e : errors)
        if (!e.empty()) throw Error(e);
    for (const DracoPrimitive& d : compressed) apply_decoded(model, d, hidden);
}

}  // namespace glint::gltf
