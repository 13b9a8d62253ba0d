#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "image/film.h"
#include "image/frame_info.h"
#include "image/rgba_image.h"
#include "image/tonemap.h"

namespace glint {

/// How a film becomes a display-referred (PNG) image; EXR output ignores it and stays linear.
struct DisplaySettings {
    float exposure_ev = 0.0f;
    Tonemap tonemap = Tonemap::neutral;
    bool alpha = false;  ///< Write the film's alpha too (straight, as PNG defines it).
};

/// Channels of an EXR written by write_image: R G B A Z N.X N.Y N.Z albedo.R albedo.G albedo.B
/// P.X P.Y P.Z variance.R variance.G variance.B samples.
constexpr int linear_channel_count = 18;

/// Decodes an image file held in memory (PNG, JPEG, or anything else OpenImageIO reads) to
/// linear RGBA; `srgb` says the colour channels are sRGB-encoded (glTF colour textures). Grey
/// images are spread to RGB; alpha defaults to 1. Throws Error with a message naming the problem.
RgbaImage decode_image(std::span<const unsigned char> bytes, bool srgb);

/// Reads an image file as linear RGBA float, as stored (no colour conversion). Throws Error.
RgbaImage read_image(const std::filesystem::path& path);

/// The version of the OpenImageIO library the program runs with, e.g. "2.4.7".
std::string image_library_version();

/// True when OpenImageIO has a writer for the path's extension.
bool can_write_image(const std::filesystem::path& path);

/// Writes the film by the output's extension: 8-bit sRGB for PNG (and other display formats),
/// RGBA when display.alpha, with straight alpha; scene-linear float RGBA (premultiplied) plus
/// the AOV channels for EXR: Z, N.XYZ, albedo.RGB, P.XYZ (first-hit position),
/// variance.RGB (variance of the pixel's mean) and samples (samples taken). The file
/// appears atomically: it is written to a temporary beside it and renamed, so a failure leaves
/// any previous file untouched. `frame` places a region's film in its frame (EXR only). Throws
/// Error.
void write_image(const Film& film, const std::filesystem::path& path,
                 const DisplaySettings& display, const FrameInfo& frame = {});

}  // namespace glint
