#include "image/exr_parts.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <memory>

#include "base/error.h"
#include "image/atomic_write.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageInput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

/// glint's largest frame side (as `--res` allows), so a corrupt header cannot ask for terabytes.
constexpr int max_side = 32768;

std::unique_ptr<ImageInput> open_exr(const fs::path& path) {
    auto input = ImageInput::open(path.string());
    if (!input) {
        const std::string msg = OIIO::geterror();
        throw Error(path.string() + ": cannot read image: " + msg.substr(0, msg.find('\n')));
    }
    if (std::string(input->format_name()) != "openexr")
        throw Error(path.string() + ": not an EXR file (" + input->format_name() + ")");
    return input;
}

}  // namespace

PartHeader read_part_header(const fs::path& path) {
    const ImageSpec spec = open_exr(path)->spec();
    PartHeader h;
    h.path = path;
    h.display = {spec.full_x, spec.full_y, spec.full_x + spec.full_width,
                 spec.full_y + spec.full_height};
    h.data = {spec.x, spec.y, spec.x + spec.width, spec.y + spec.height};
    if (h.display.empty() || h.display.width() > max_side || h.display.height() > max_side)
        throw Error(path.string() + ": display window " + std::to_string(spec.full_width) + "x" +
                    std::to_string(spec.full_height) + " is empty or larger than " +
                    std::to_string(max_side) + " a side");
    h.channels.assign(spec.channelnames.begin(), spec.channelnames.end());
    for (const OIIO::ParamValue& p : spec.extra_attribs) {
        const std::string name = p.name().string();
        if (name.rfind("glint:", 0) == 0) h.settings.emplace_back(name, p.get_string());
    }
    std::sort(h.settings.begin(), h.settings.end());
    return h;
}

ChannelImage assemble_parts(std::span<const PartHeader> parts) {
    ChannelImage frame;
    const PixelWindow& display = parts.front().display;
    frame.width = display.width();
    frame.height = display.height();
    frame.names = parts.front().channels;
    const std::size_t n = frame.names.size();
    frame.values.resize(std::size_t(frame.width) * std::size_t(frame.height) * n);
    const auto xstride = OIIO::stride_t(n * sizeof(float));
    const auto ystride = xstride * frame.width;
    for (const PartHeader& part : parts) {
        auto input = open_exr(part.path);
        float* origin = frame.values.data() +
                        (std::size_t(part.data.y0 - display.y0) * std::size_t(frame.width) +
                         std::size_t(part.data.x0 - display.x0)) *
                            n;
        if (!input->read_image(0, 0, 0, int(n), TypeDesc::FLOAT, origin, xstride, ystride)) {
            const std::string msg = input->geterror();
            throw Error(part.path.string() +
                        ": cannot read pixels: " + msg.substr(0, msg.find('\n')));
        }
    }
    return frame;
}

void write_frame_exr(const ChannelImage& frame, const PartHeader& like, const fs::path& path) {
    ImageSpec spec = open_exr(like.path)->spec();
    spec.x = spec.full_x;
    spec.y = spec.full_y;
    spec.width = frame.width;
    spec.height = frame.height;
    spec.tile_width = spec.tile_height = 0;  // Scanlines, as glint render writes.
    spec.set_format(TypeDesc::FLOAT);
    spec.channelformats.clear();
    // Wraps the frame's pixels rather than copying them: merge needs one frame of memory.
    const OIIO::ImageBuf buf(spec, const_cast<float*>(frame.values.data()));
    write_atomically(buf, path, TypeDesc::FLOAT);
}

}  // namespace glint
