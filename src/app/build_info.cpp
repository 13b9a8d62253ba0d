#include "app/build_info.h"

#include "app/version.h"
#include "image/image_io.h"

namespace glint {

std::string version_text() {
#if defined(__AVX2__) && defined(__FMA__)
    const char* simd = "AVX2+FMA";
#else
    const char* simd = "SSE2";
#endif
    return std::string(glint_version) + "\ncommit " + build_commit + "\nsimd " + simd +
           "\nopenimageio " + image_library_version();
}

}  // namespace glint
