#include "image/mipmap.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "base/error.h"

namespace glint {
namespace {

using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

/// The image's own pixels seen as a read-only ImageBuf, without a copy.
ImageBuf wrap(const RgbaImage& img) {
    return ImageBuf(ImageSpec(img.width, img.height, 4, TypeDesc::FLOAT),
                    const_cast<glm::vec4*>(img.pixels.data()));
}

RgbaImage from_buf(const ImageBuf& buf) {
    RgbaImage out;
    out.width = buf.spec().width;
    out.height = buf.spec().height;
    out.pixels.resize(std::size_t(out.width) * out.height);
    buf.get_pixels(buf.roi(), TypeDesc::FLOAT, out.pixels.data());
    return out;
}

}  // namespace

std::vector<RgbaImage> mip_levels(const RgbaImage& level0) {
    std::vector<RgbaImage> levels;
    if (level0.width <= 0 || level0.height <= 0) return levels;
    ImageBuf prev = wrap(level0);
    int w = level0.width, h = level0.height;
    while (w > 1 && h > 1) {
        w /= 2;
        h /= 2;
        ImageBuf next;
        // The box filter, widened by OIIO to the size ratio, averages each output texel's area
        // of the level above (2x2 texels for even sizes). One thread: glint starts its threads
        // in render/ only, and the result must not depend on a pool's scheduling.
        if (!OIIO::ImageBufAlgo::resize(next, prev, "box", 0.0f, OIIO::ROI(0, w, 0, h, 0, 1, 0, 4),
                                        1))
            throw Error("cannot build mipmaps: " + next.geterror());
        levels.push_back(from_buf(next));
        prev = std::move(next);
    }
    return levels;
}

}  // namespace glint
