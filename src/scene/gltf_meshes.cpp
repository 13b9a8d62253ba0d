#include "scene/gltf_meshes.h"

#include <cmath>
#include <optional>

#include "geometry/finite.h"
#include "scene/gltf_accessors.h"
#include "scene/tangents.h"

namespace glint::gltf {
namespace {

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "POINTS";
        case TINYGLTF_MODE_LINE:
            return "LINES";
        case TINYGLTF_MODE_LINE_LOOP:
            return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP:
            return "LINE_STRIP";
        default:
            return "an unknown mode";
    }
}

/// Vertex indices of a primitive's triangles, for the three triangle topologies (glTF 3.7.2.1).
std::vector<glm::uvec3> assemble(int mode, const std::vector<uint32_t>& v) {
    std::vector<glm::uvec3> tris;
    const std::size_t n = v.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (std::size_t i = 0; i + 2 < n; i += 3) tris.push_back({v[i], v[i + 1], v[i + 2]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        // Every other triangle is flipped so that all keep the strip's winding.
        for (std::size_t i = 0; i + 2 < n; ++i)
            tris.push_back(i % 2 == 0 ? glm::uvec3{v[i], v[i + 1], v[i + 2]}
                                      : glm::uvec3{v[i + 1], v[i], v[i + 2]});
    } else {  // TRIANGLE_FAN
        for (std::size_t i = 1; i + 1 < n; ++i) tris.push_back({v[i], v[i + 1], v[0]});
    }
    return tris;
}

template <typename Vec, int N>
std::vector<Vec> to_vectors(const std::vector<float>& f, int stride = N) {
    std::vector<Vec> out(f.size() / stride);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < N; ++c) out[i][c] = f[i * stride + c];
    return out;
}

/// Keeps a vertex attribute only if it has one value per vertex.
template <typename Vec>
void check_count(const Context& ctx, const std::vector<Vec>& attr, std::size_t vertices,
                 const std::string& who, const char* name) {
    if (!attr.empty()) check_vertex_count(ctx, attr.size(), vertices, who, name);
}

/// The texture whose UVs define glTF material `material`'s tangent frame: its normal map, else
/// its clearcoat's, else its anisotropy texture, else (for an anisotropic material without one)
/// UV set 0; none for other materials and the default one. A primitive has one tangent frame:
/// with several maps, the first of these defines it.
std::optional<TextureRef> tangent_frame_map(const std::vector<Material>& materials, int material) {
    if (material < 0 || std::size_t(material) + 1 >= materials.size()) return std::nullopt;
    const Material& m = materials[material];
    for (const TextureRef* ref :
         {&m.normal_texture, &m.clearcoat_normal_texture, &m.anisotropy_texture})
        if (ref->texture >= 0) return *ref;
    if (m.anisotropy_strength > 0.0f) return TextureRef{};
    return std::nullopt;
}

/// Per-vertex tangents for the normal map's UVs as the lookup sees them, after
/// KHR_texture_transform (so a rotated normal map gets a rotated frame, as in the Khronos
/// sample viewer's generated tangents); empty when the primitive lacks those UVs.
std::vector<glm::vec4> tangents_for(const PrimitiveData& p, const TextureRef& map) {
    const auto& raw = map.texcoord == 1 && !p.texcoords1.empty() ? p.texcoords1 : p.texcoords0;
    if (raw.empty()) return {};
    std::vector<glm::vec2> uvs(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) uvs[i] = map.transform(raw[i]);
    return generate_tangents(p.positions, p.normals, uvs, p.triangles);
}

/// from[corner[i]] for each i: a per-vertex array (of `stride` values per vertex) re-indexed.
template <typename T>
std::vector<T> gather(const std::vector<T>& from, const std::vector<uint32_t>& corner,
                      std::size_t stride = 1) {
    std::vector<T> to;
    if (from.empty()) return to;
    // Sized once: growing by doubling touches twice the memory and holds 1.5 times it at the
    // last step, which on a 2M-triangle mesh is hundreds of megabytes of page faults.
    to.reserve(corner.size() * stride);
    for (uint32_t c : corner)
        to.insert(to.end(), from.begin() + std::ptrdiff_t(c * stride),
                  from.begin() + std::ptrdiff_t((c + 1) * stride));
    return to;
}

/// Replaces the primitive by a triangle soup (three fresh vertices per triangle).
void unweld(PrimitiveData& p) {
    std::vector<uint32_t> corner;
    corner.reserve(3 * p.triangles.size());
    for (const glm::uvec3& t : p.triangles)
        for (int k = 0; k < 3; ++k) corner.push_back(t[k]);
    p.positions = gather(p.positions, corner);
    p.texcoords0 = gather(p.texcoords0, corner);
    p.texcoords1 = gather(p.texcoords1, corner);
    p.colors = gather(p.colors, corner);
    p.tangents = gather(p.tangents, corner);
    for (MorphTarget& t : p.targets) {
        t.positions = gather(t.positions, corner);
        t.normals = gather(t.normals, corner);
        t.tangents = gather(t.tangents, corner);
    }
    const std::size_t n = p.influences.per_vertex;
    p.influences.joints = gather(p.influences.joints, corner, n);
    p.influences.weights = gather(p.influences.weights, corner, n);
    for (uint32_t i = 0; i < p.triangles.size(); ++i)
        p.triangles[i] = {3 * i, 3 * i + 1, 3 * i + 2};
}

}  // namespace

std::vector<PrimitiveData> decode_mesh(const Context& ctx, int index,
                                       const std::vector<Material>& materials) {
    const tinygltf::Mesh& mesh = ctx.model.meshes[index];
    const std::string mesh_who = mesh_name(ctx.model, index);
    std::vector<PrimitiveData> out;
    std::size_t unnormalized = 0;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const tinygltf::Primitive& prim = mesh.primitives[pi];
        const std::string who = mesh_who + " primitive " + std::to_string(pi);
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ctx.warn(who + ": mode " + mode_name(prim.mode) +
                     " skipped (glint renders triangles only)");
            continue;
        }
        auto attribute = [&](const char* name) {
            auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        const int position = attribute("POSITION");
        if (position < 0) {
            ctx.warn(who + ": no POSITION attribute; skipped");
            continue;
        }
        PrimitiveData p;
        p.material = prim.material;
        p.primitive = pi;
        p.positions = to_vectors<glm::vec3, 3>(read_floats(ctx, position, 3));
        const std::size_t vertices = p.positions.size();
        if (int a = attribute("NORMAL"); a >= 0)
            p.normals = to_vectors<glm::vec3, 3>(read_floats(ctx, a, 3));
        if (int a = attribute("TEXCOORD_0"); a >= 0)
            p.texcoords0 = to_vectors<glm::vec2, 2>(read_floats(ctx, a, 2));
        if (int a = attribute("TEXCOORD_1"); a >= 0)
            p.texcoords1 = to_vectors<glm::vec2, 2>(read_floats(ctx, a, 2));
        if (int a = attribute("COLOR_0"); a >= 0) {
            int comps = 4;
            const std::vector<float> c = read_floats(ctx, a, 4, 3, &comps);
            p.colors.resize(c.size() / comps);
            for (std::size_t i = 0; i < p.colors.size(); ++i)
                p.colors[i] = {c[i * comps], c[i * comps + 1], c[i * comps + 2],
                               comps == 4 ? c[i * comps + 3] : 1.0f};
        }
        check_count(ctx, p.normals, vertices, who, "NORMAL");
        check_count(ctx, p.texcoords0, vertices, who, "TEXCOORD_0");
        check_count(ctx, p.texcoords1, vertices, who, "TEXCOORD_1");
        check_count(ctx, p.colors, vertices, who, "COLOR_0");
        p.has_normals = !p.normals.empty();
        // glTF 3.7.2.1: without normals, the file's tangents must be ignored.
        if (int a = attribute("TANGENT"); a >= 0 && p.has_normals) {
            p.tangents = to_vectors<glm::vec4, 4>(read_floats(ctx, a, 4));
            check_count(ctx, p.tangents, vertices, who, "TANGENT");
            for (glm::vec4& t : p.tangents) t.w = t.w < 0.0f ? -1.0f : 1.0f;
        }
        p.targets =
            read_morph_targets(ctx, prim, vertices, p.has_normals, !p.tangents.empty(), who);
        p.influences = read_skin_influences(ctx, prim, vertices, who, unnormalized);

        std::vector<uint32_t> indices;
        if (prim.indices >= 0) {
            indices = read_indices(ctx, prim.indices);
            for (uint32_t i : indices)
                if (i >= vertices)
                    ctx.fail("accessor " + std::to_string(prim.indices) + ": index " +
                             std::to_string(i) + " exceeds vertex count " +
                             std::to_string(vertices) + " (" + who + ")");
        } else {
            indices.resize(vertices);
            for (uint32_t i = 0; i < vertices; ++i) indices[i] = i;
        }
        p.triangles = assemble(prim.mode, indices);

        // Triangles with a NaN or infinite corner cannot be rendered; drop them, say so once.
        std::size_t dropped = 0;
        std::erase_if(p.triangles, [&](const glm::uvec3& t) {
            const bool bad = !is_finite(p.positions[t.x]) || !is_finite(p.positions[t.y]) ||
                             !is_finite(p.positions[t.z]);
            dropped += bad;
            return bad;
        });
        if (dropped)
            ctx.warn(who + ": " + std::to_string(dropped) +
                     " triangles with NaN or infinite positions skipped");
        if (!p.has_normals) unweld(p);
        // Tangents from the normal (or anisotropy) map's UVs, in mesh space like the file's own
        // would be; after unwelding, so that flat-shaded triangles get their face's tangent.
        if (const auto map = tangent_frame_map(materials, p.material); map && p.tangents.empty())
            p.tangents = tangents_for(p, *map);
        if (!p.triangles.empty()) out.push_back(std::move(p));
    }
    if (unnormalized)
        ctx.warn(mesh_who + ": the skin weights of " + std::to_string(unnormalized) +
                 " vertices do not sum to 1; normalized");
    return out;
}

}  // namespace glint::gltf
