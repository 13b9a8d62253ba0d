#include "image/atomic_write.h"

#include <unistd.h>
#include <string>
#include <system_error>

#include "base/error.h"

namespace glint {

namespace fs = std::filesystem;

namespace {

/// A temporary name beside the target, keeping its extension so OIIO picks the same format.
fs::path temp_path_for(const fs::path& path) {
    std::string name = ".";
    name += path.stem().string();
    name += ".tmp";
    name += std::to_string(getpid());
    name += path.extension().string();
    fs::path tmp = path;
    tmp.replace_filename(name);
    return tmp;
}

}  // namespace

void write_atomically(const OIIO::ImageBuf& buf, const fs::path& path, OIIO::TypeDesc format) {
    const fs::path tmp = temp_path_for(path);
    if (!buf.write(tmp.string(), format)) {
        std::error_code ec;
        fs::remove(tmp, ec);
        std::string msg = buf.geterror();
        if (msg.empty()) msg = "write failed";
        throw Error(path.string() + ": cannot write image: " + msg.substr(0, msg.find('\n')));
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(path.string() + ": cannot write image: " + ec.message());
    }
}

}  // namespace glint
