#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "image/channel_image.h"
#include "image/frame_info.h"
#include "image/pixel_window.h"

namespace glint {

/// What an EXR part of a frame says about itself, without its pixels.
struct PartHeader {
    std::filesystem::path path;
    PixelWindow display;  ///< The whole frame (the EXR display window).
    PixelWindow data;     ///< The pixels the file holds (the EXR data window).
    std::vector<std::string> channels;
    ImageAttributes settings;  ///< The attributes named glint:*, sorted by name, as text.
};

/// Reads an EXR file's header. Throws Error naming the file when it cannot be read, is not an
/// EXR or has an absurd size.
PartHeader read_part_header(const std::filesystem::path& path);

/// Reads every part's pixels into its data window of one frame, parts[0].display. The caller has
/// checked that the parts share display window and channels and tile the frame. Throws Error.
ChannelImage assemble_parts(std::span<const PartHeader> parts);

/// Writes `frame` atomically as a float EXR with the header attributes of the part `like`
/// (compression, glint:* settings, ...), its data window the whole display window. Throws Error.
void write_frame_exr(const ChannelImage& frame, const PartHeader& like,
                     const std::filesystem::path& path);

}  // namespace glint
