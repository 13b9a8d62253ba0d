#include "app/environment_setup.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "base/error.h"
#include "image/image_io.h"
#include "render/sky.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

/// Whether the file's extension names an 8-bit, sRGB-encoded display format.
bool is_display_format(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".webp" || ext == ".bmp";
}

}  // namespace

RgbaImage read_environment_image(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) throw Error(file.string() + ": no such file");
    if (!fs::is_regular_file(file, ec)) throw Error(file.string() + ": not a regular file");
    if (!is_display_format(file)) return read_image(file);
    std::ifstream in(file, std::ios::binary);
    const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in),
                                           std::istreambuf_iterator<char>()};
    if (!in && !in.eof()) throw Error(file.string() + ": cannot read file");
    try {
        return decode_image(bytes, true);
    } catch (const Error& e) {
        throw Error(file.string() + ": " + e.what());
    }
}

Environment make_environment(const EnvironmentArgs& args, const Scene& scene, bool quiet) {
    using Kind = EnvironmentArgs::Kind;
    const EnvironmentPlacement placement{args.intensity, args.rotate_degrees};
    switch (args.kind) {
        case Kind::none:
            return Environment();
        case Kind::constant:
            return Environment(args.radiance * args.intensity);
        case Kind::sky: {
            SkyModel sky;
            sky.sun_elevation_degrees = args.sun_elevation_degrees;
            return Environment::equirect(tabulate_sky(sky), placement);
        }
        case Kind::map:
            return Environment::equirect(read_environment_image(args.file), placement);
        case Kind::scene_default:
            break;
    }
    if (default_environment(scene).is_black()) return Environment();
    if (!quiet)
        std::cerr << "glint: " << scene.source
                  << " has no lights; lighting it with a uniform white environment\n";
    return Environment(glm::vec3(args.intensity));
}

}  // namespace glint
