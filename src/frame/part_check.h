#pragma once

#include <span>

#include "image/exr_parts.h"
#include "image/image_io.h"

namespace glint {

/// Checks that EXR parts make up one frame: the same display window, channels and glint:*
/// settings as the first part, none interrupted (glint:partial), data windows that tile the
/// display window exactly. Throws Error naming the offending part (and pixels).
void check_parts(std::span<const PartHeader> parts);

/// The exposure and tone curve a part records (glint:exposure, glint:tonemap). Throws Error.
DisplaySettings recorded_display(const PartHeader& part);

}  // namespace glint
