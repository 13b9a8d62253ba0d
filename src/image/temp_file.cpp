#include "image/temp_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "base/error.h"

namespace glint {

namespace fs = std::filesystem;

TempFile::TempFile(std::span<const unsigned char> bytes, const std::string& suffix) {
    std::error_code ec;
    fs::path dir = fs::temp_directory_path(ec);
    if (ec) dir = "/tmp";
    std::string name = (dir / ("glint-XXXXXX" + suffix)).string();
    const int fd = mkstemps(name.data(), int(suffix.size()));
    if (fd < 0)
        throw Error("cannot create a temporary file in " + dir.string() + ": " +
                    std::strerror(errno));
    path_ = name;
    std::size_t written = 0;
    int error = 0;
    while (written < bytes.size() && error == 0) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n > 0)
            written += std::size_t(n);
        else if (n == 0)
            error = EIO;  // No progress: a full disk that does not say so.
        else if (errno != EINTR)
            error = errno;
    }
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error != 0) {
        fs::remove(path_, ec);  // The destructor does not run for a throwing constructor.
        throw Error("cannot write the temporary file " + path_.string() + ": " +
                    std::strerror(error));
    }
}

TempFile::~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
}

}  // namespace glint
