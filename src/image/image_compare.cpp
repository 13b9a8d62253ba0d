#include "image/image_compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/error.h"

namespace glint {

CompareResult compare_images(const std::filesystem::path& actual,
                             const std::filesystem::path& expected, const CompareSettings& settings,
                             const std::optional<std::filesystem::path>& diff_path) {
    OIIO::ImageBuf a(actual.string()), b(expected.string());
    if (!a.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw Error(actual.string() + ": cannot read image: " + a.geterror());
    if (!b.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw Error(expected.string() + ": cannot read image: " + b.geterror());
    const auto& sa = a.spec();
    const auto& sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels)
        throw Error(actual.string() + ": size " + std::to_string(sa.width) + "x" +
                    std::to_string(sa.height) + "x" + std::to_string(sa.nchannels) +
                    " differs from " + expected.string() + " (" + std::to_string(sb.width) + "x" +
                    std::to_string(sb.height) + "x" + std::to_string(sb.nchannels) + ")");

    const auto cmp =
        OIIO::ImageBufAlgo::compare(a, b, settings.fail_threshold, settings.warn_threshold);
    CompareResult r;
    r.mean_error = cmp.meanerror;
    r.rms_error = cmp.rms_error;
    r.psnr = cmp.PSNR;
    r.max_error = cmp.maxerror;
    r.max_x = cmp.maxx;
    r.max_y = cmp.maxy;
    r.pixels_failed = cmp.nfail;
    r.pixels_warned = cmp.nwarn;
    r.pixels = std::size_t(sa.width) * sa.height;
    const double failed_percent = 100.0 * double(r.pixels_failed) / double(r.pixels);
    r.passed = failed_percent <= settings.fail_percent && r.max_error <= settings.hard_fail;

    if (!r.passed && diff_path) {
        OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
        diff = OIIO::ImageBufAlgo::mul(diff, 4.0f);
        diff.write(diff_path->string());
    }
    return r;
}

}  // namespace glint
