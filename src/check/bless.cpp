#include "check/bless.h"

#include <unistd.h>

#include "base/error.h"

namespace glint {

void bless(const std::filesystem::path& render, const std::filesystem::path& golden) {
    namespace fs = std::filesystem;
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on a chain of string additions.
    std::string name = ".";
    name += golden.filename().string();
    name += ".tmp";
    name += std::to_string(getpid());
    fs::path tmp = golden;
    tmp.replace_filename(name);
    std::error_code ec;
    if (!golden.parent_path().empty()) fs::create_directories(golden.parent_path(), ec);
    fs::copy_file(render, tmp, fs::copy_options::overwrite_existing, ec);
    if (!ec) fs::rename(tmp, golden, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw Error(golden.string() + ": cannot bless: " + ec.message());
    }
}

}  // namespace glint
