#include "app/render_settings.h"

#include <cstdio>
#include <fstream>
#include <vector>

#include "app/render_flags.h"
#include "app/version.h"
#include "base/error.h"

namespace glint {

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

ImageAttributes render_settings(const RenderArgs& args, int width, int height) {
    ImageAttributes out{{"glint:version", glint_version},
                        {"glint:scene", file_identity(args.scene)}};
    for (const RenderFlag& flag : render_flags())
        if (flag.record) out.emplace_back(flag.attribute, flag.record(args, {width, height}));
    return out;
}

ImageAttributes camera_attributes(const CameraSpec& view) {
    // "%.9g" round-trips a float exactly. Built by appending: GCC 12 at -O3 warns falsely
    // (-Wrestrict) about a literal + std::string&& here.
    std::string matrix, projection;
    auto append = [](std::string& text, const char* label, float v) {
        char number[48];
        std::snprintf(number, sizeof number, "%s%.9g", label, double(v));
        text += number;
    };
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            append(matrix, matrix.empty() ? "" : " ", view.to_world[column][row]);
    if (view.projection == Projection::perspective) {
        append(projection, "perspective yfov ", view.yfov);
    } else {
        append(projection, "orthographic xmag ", view.xmag);
        append(projection, " ymag ", view.ymag);
    }
    return {{"glint:camera_to_world", matrix}, {"glint:camera_projection", projection}};
}

}  // namespace glint
