#pragma once

// Internal to src/image/: a scratch copy of encoded bytes for a decoder that reads only files.

#include <filesystem>
#include <span>
#include <string>

namespace glint {

/// A file in the system's temporary folder (TMPDIR, else /tmp) holding `bytes`, under a new
/// unique name "glint-XXXXXX<suffix>" created exclusively with mode 0600 (mkstemps), so it never
/// touches or reveals another file. It is removed when the object goes out of scope, also when
/// an exception unwinds past it. Throws Error when it cannot be created or written.
class TempFile {
  public:
    TempFile(std::span<const unsigned char> bytes, const std::string& suffix);
    ~TempFile();
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

}  // namespace glint
