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

/// The environment a render is lit by: the one --env asked for, else glint's studio
/// (render/studio.h) turned by `camera_yaw_degrees` so that its layout follows the camera. The
/// scene's own lights add to it. --env-intensity scales either. Throws Error when a map cannot
/// be read.
Environment make_environment(const EnvironmentArgs& args, float camera_yaw_degrees);

/// The camera's heading about +Y in degrees, as EnvironmentPlacement turns maps: 0 for a camera
/// on +Z looking towards -Z, 90 for one on +X looking towards -X.
float camera_yaw_degrees(const CameraSpec& camera);

}  // namespace glint
