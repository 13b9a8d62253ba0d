#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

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

/// A frame of interleaved float channels, row 0 at the top.
struct ChannelImage {
    int width = 0, height = 0;
    std::vector<std::string> channels;
    std::vector<float> pixels;  ///< Channel c of (x, y) at (y * width + x) * channels + c.

    /// The index of the named channel, or -1.
    int channel(const std::string& name) const;
    float at(int x, int y, int c) const {
        return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * channels.size() +
                      std::size_t(c)];
    }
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
