#pragma once

#include <string>
#include <utility>
#include <vector>

namespace glint {

/// Named string values recorded in an image's header (EXR attributes), in order.
using ImageAttributes = std::vector<std::pair<std::string, std::string>>;

/// Where a film sits in the full frame, and what to record with it. EXR output keeps both (the
/// display window is the frame, the data window the film); display formats hold only the
/// film's pixels and no attributes.
struct FrameInfo {
    int x = 0, y = 0;                     ///< The film's top-left pixel in the frame.
    int full_width = 0, full_height = 0;  ///< The frame's size; 0 = the film is the frame.
    ImageAttributes attributes;           ///< Written as string attributes, e.g. glint:spp.
};

}  // namespace glint
