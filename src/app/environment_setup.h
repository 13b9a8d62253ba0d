#pragma once

#include <filesystem>

#include "app/cli.h"
#include "image/rgba_image.h"
#include "render/environment.h"
#include "scene/scene.h"

namespace glint {

/// Reads an equirectangular environment image as linear RGB(A): PNG, JPEG, WebP and BMP (8-bit
/// display formats) are decoded from sRGB, anything else OpenImageIO reads (HDR, EXR, PFM, TIFF)
/// is taken as stored. Throws Error naming the file when it is missing or unreadable.
RgbaImage read_environment_image(const std::filesystem::path& file);

/// The environment a render is lit by: the one --env asked for, else the scene's default
/// (default_environment), announced on stderr unless `quiet` when it is the white fallback.
/// --env-intensity scales either. Throws Error when a map cannot be read.
Environment make_environment(const EnvironmentArgs& args, const Scene& scene, bool quiet);

}  // namespace glint
