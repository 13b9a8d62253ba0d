#pragma once

#include <filesystem>
#include <string>

namespace glint {

/// <build>/test_output/<name>, created if missing: where a test leaves the files it writes.
inline std::filesystem::path test_output_dir(const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::path(GLINT_BINARY_DIR) / "test_output" / name;
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace glint
