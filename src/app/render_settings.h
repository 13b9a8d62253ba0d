#pragma once

#include <filesystem>
#include <string>

#include "app/cli.h"
#include "image/frame_info.h"
#include "scene/scene.h"

namespace glint {

/// Everything that must be equal for EXR parts to belong to one frame, as glint:* attributes:
/// glint's version, the scene's identity and every setting that changes pixel values or their
/// display (for merging to PNG), the resolution as resolved. Not the thread count, --quiet or
/// the region. Each render flag's entry in render_flags.cpp says which attribute records it.
ImageAttributes render_settings(const RenderArgs& args, int width, int height);

/// The view a frame was rendered from, so that another renderer or a compositor can match it:
/// glint:camera_to_world (16 numbers, column-major as a glTF node matrix; the camera looks
/// down its -Z with +Y up) and glint:camera_projection ("perspective yfov Y", radians, or
/// "orthographic xmag X ymag Y"). Per frame: a turntable's frames differ.
ImageAttributes camera_attributes(const CameraSpec& view);

/// "NAME, SIZE bytes, fnv1a64 HEX": a file by its name and contents, not its folder, so copies
/// of a scene on different machines match. Throws Error when it cannot be read.
std::string file_identity(const std::filesystem::path& path);

}  // namespace glint
