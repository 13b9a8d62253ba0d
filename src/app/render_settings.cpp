#include "app/render_settings.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <vector>

#include "app/version.h"
#include "base/error.h"

namespace glint {
namespace {

/// The shortest text that reads back as the same float.
std::string float_text(float v) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    return std::string(text, ec == std::errc() ? end : text);
}

/// Everything --env and its companions chose; a map by its file's identity, so that parts lit
/// by different copies of the same map still match.
std::string environment_text(const EnvironmentArgs& env) {
    using Kind = EnvironmentArgs::Kind;
    std::string kind;
    switch (env.kind) {
        case Kind::scene_default:
            kind = "default";
            break;
        case Kind::none:
            kind = "none";
            break;
        case Kind::constant:
            kind = float_text(env.radiance.x) + "," + float_text(env.radiance.y) + "," +
                   float_text(env.radiance.z);
            break;
        case Kind::sky:
            kind = "sky, sun elevation " + float_text(env.sun_elevation_degrees);
            break;
        case Kind::map:
            kind = "map " + file_identity(env.file);
            break;
    }
    return kind + ", intensity " + float_text(env.intensity) + ", rotate " +
           float_text(env.rotate_degrees);
}

}  // namespace

std::string file_identity(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot read the file to record its identity");
    // FNV-1a, 64 bits: defined byte by byte, so every machine and compiler agrees (std::hash
    // does not promise that), and fast enough next to loading the scene.
    uint64_t hash = 14695981039346656037ull;
    uint64_t size = 0;
    std::vector<char> chunk(1 << 16);
    while (in.read(chunk.data(), std::streamsize(chunk.size())) || in.gcount() > 0) {
        const auto n = std::size_t(in.gcount());
        for (std::size_t i = 0; i < n; ++i) hash = (hash ^ uint8_t(chunk[i])) * 1099511628211ull;
        size += n;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)hash);
    return path.filename().string() + ", " + std::to_string(size) + " bytes, fnv1a64 " + hex;
}

ImageAttributes render_settings(const RenderArgs& a, int width, int height) {
    return {
        {"glint:version", glint_version},
        {"glint:scene", file_identity(a.scene)},
        {"glint:scene_index", std::to_string(a.scene_index)},
        {"glint:camera", a.camera},
        {"glint:resolution", std::to_string(width) + "x" + std::to_string(height)},
        {"glint:spp", std::to_string(a.spp)},
        {"glint:seed", std::to_string(a.seed)},
        {"glint:integrator", a.integrator},
        {"glint:max_depth", std::to_string(a.max_depth)},
        {"glint:env", environment_text(a.environment)},
        {"glint:exposure", float_text(a.exposure)},
        {"glint:tonemap", a.tonemap},
        {"glint:clamp", float_text(a.clamp)},
        {"glint:transparent", a.transparent ? "true" : "false"},
        {"glint:filter", a.filter + ", radius " + float_text(a.filter_radius)},
        {"glint:noise", float_text(a.noise)},
    };
}

}  // namespace glint
