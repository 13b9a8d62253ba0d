#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "image/image_io.h"

namespace glint {

/// An image with named float channels, interleaved, row 0 at the top. Unlike RgbaImage it keeps
/// every channel of the file (an EXR's AOVs such as `variance.R`), so tools can pick them by name.
struct ChannelImage {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;  ///< Channel names as stored ("R", "G", "B", "A", "Z", ...).
    std::vector<float> values;       ///< width * height * names.size(), pixel-interleaved.

    int channels() const { return int(names.size()); }
    std::size_t pixels() const { return std::size_t(width) * std::size_t(height); }
    /// The index of the channel called `name`, or -1.
    int find(std::string_view name) const;
    float at(std::size_t pixel, int channel) const {
        return values[pixel * names.size() + channel];
    }
};

/// Reads every channel of an image file as float, as stored (PNG stays sRGB-encoded, EXR stays
/// linear). Throws Error naming the file.
ChannelImage read_channels(const std::filesystem::path& path);

/// The listed channels of `image`, in that order (all must exist; throws Error otherwise).
ChannelImage select_channels(const ChannelImage& image, const std::vector<std::string>& names,
                             const std::string& what);

/// Writes the first three channels of `rgb`, taken as scene-linear colour, to a display image
/// (PNG) through glint's film writer: exposure, tone curve, sRGB, atomic write. Throws Error.
void write_display_image(const ChannelImage& rgb, const std::filesystem::path& path,
                         const DisplaySettings& display);

}  // namespace glint
