#include "image/image_compare.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>

#include "base/error.h"
#include "image/channel_image.h"

namespace glint {
namespace {

void check_same_size(const OIIO::ImageSpec& sa, const OIIO::ImageSpec& sb, const std::string& a,
                     const std::string& b) {
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels)
        throw Error(a + ": size " + std::to_string(sa.width) + "x" + std::to_string(sa.height) +
                    "x" + std::to_string(sa.nchannels) + " differs from " + b + " (" +
                    std::to_string(sb.width) + "x" + std::to_string(sb.height) + "x" +
                    std::to_string(sb.nchannels) + ")");
}

CompareResult compare_buffers(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                              const CompareSettings& settings) {
    const auto cmp =
        OIIO::ImageBufAlgo::compare(a, b, settings.fail_threshold, settings.warn_threshold);
    CompareResult r;
    r.mean_error = cmp.meanerror;
    r.rms_error = cmp.rms_error;
    // Peak 1 for any image, so that PSNR follows the RMS error also for HDR (OIIO's PSNR for
    // values above 1 does not).
    r.psnr = r.rms_error > 0.0 ? 20.0 * std::log10(1.0 / r.rms_error) : INFINITY;
    r.max_error = cmp.maxerror;
    r.max_x = cmp.maxx;
    r.max_y = cmp.maxy;
    r.pixels_failed = cmp.nfail;
    r.pixels_warned = cmp.nwarn;
    r.pixels = std::size_t(a.spec().width) * a.spec().height;
    const double failed_percent = 100.0 * double(r.pixels_failed) / double(r.pixels);
    r.passed = failed_percent <= settings.fail_percent && r.max_error <= settings.hard_fail;
    return r;
}

/// Wraps the image's pixels (no copy) for OpenImageIO's algorithms.
OIIO::ImageBuf wrap(const ChannelImage& image) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels(), OIIO::TypeDesc::FLOAT);
    return OIIO::ImageBuf(spec, const_cast<float*>(image.values.data()));
}

}  // namespace

CompareResult compare_images(const ChannelImage& actual, const ChannelImage& expected,
                             const CompareSettings& settings) {
    const OIIO::ImageBuf a = wrap(actual), b = wrap(expected);
    check_same_size(a.spec(), b.spec(), "new image", "golden");
    return compare_buffers(a, b, settings);
}

}  // namespace glint
