#include "app/environment_setup.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <iterator>
#include <string>
#include <vector>

#include "base/error.h"
#include "image/image_io.h"
#include "render/sky.h"
#include "render/studio.h"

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

Environment make_environment(const EnvironmentArgs& args, float camera_yaw_degrees) {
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
    // The studio turns with the camera, so that its key light is always at the viewer's upper
    // left; --env-rotate turns it further.
    return Environment::equirect(tabulate_studio(StudioModel{}),
                                 {args.intensity, camera_yaw_degrees + args.rotate_degrees});
}

float camera_yaw_degrees(const CameraSpec& camera) {
    // The horizontal direction from the model to the viewer: the camera's backward axis, or for
    // a camera looking straight up or down, its image's downward axis.
    const glm::vec3 back = glm::vec3(camera.to_world[2]);
    const glm::vec3 down = -glm::vec3(camera.to_world[1]);
    const glm::vec2 h = std::abs(back.x) + std::abs(back.z) > 1e-3f * glm::length(back)
                            ? glm::vec2(back.x, back.z)
                            : glm::vec2(down.x, down.z);
    if (h == glm::vec2(0.0f)) return 0.0f;
    return glm::degrees(std::atan2(h.x, h.y));
}

}  // namespace glint
