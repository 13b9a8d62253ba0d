#pragma once
// Internal to src/image/: the one place images reach the disk. Not for other modules (it shows
// OpenImageIO types).

#include <OpenImageIO/imagebuf.h>

#include <filesystem>

namespace glint {

/// Writes buf to path through a temporary file beside it (same extension, so OpenImageIO picks
/// the same format) renamed into place, so a failure leaves any previous file untouched. Throws
/// Error naming the path.
void write_atomically(const OIIO::ImageBuf& buf, const std::filesystem::path& path,
                      OIIO::TypeDesc format);

}  // namespace glint
