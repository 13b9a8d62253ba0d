#include "image/channel_image.h"

#include <OpenImageIO/imagebuf.h>

#include <algorithm>

#include "base/error.h"

namespace glint {

int ChannelImage::find(std::string_view name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : int(it - names.begin());
}

ChannelImage read_channels(const std::filesystem::path& path) {
    // read_image refuses absurd sizes and unreadable files with glint's messages first.
    read_image(path);
    OIIO::ImageBuf buf(path.string());
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw Error(path.string() + ": cannot read image: " + buf.geterror());
    const OIIO::ImageSpec& spec = buf.spec();
    ChannelImage out;
    out.width = spec.width;
    out.height = spec.height;
    out.names = spec.channelnames;
    out.values.resize(out.pixels() * out.names.size());
    if (!buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, out.values.data()))
        throw Error(path.string() + ": cannot read pixels: " + buf.geterror());
    return out;
}

ChannelImage select_channels(const ChannelImage& image, const std::vector<std::string>& names,
                             const std::string& what) {
    std::vector<int> index;
    for (const std::string& n : names) {
        const int c = image.find(n);
        if (c < 0) throw Error(what + ": has no channel '" + n + "'");
        index.push_back(c);
    }
    ChannelImage out;
    out.width = image.width;
    out.height = image.height;
    out.names = names;
    out.values.reserve(image.pixels() * names.size());
    for (std::size_t p = 0; p < image.pixels(); ++p)
        for (int c : index) out.values.push_back(image.at(p, c));
    return out;
}

void write_display_image(const ChannelImage& rgb, const std::filesystem::path& path,
                         const DisplaySettings& display) {
    if (rgb.channels() < 3) throw Error(path.string() + ": need three colour channels");
    Film film(rgb.width, rgb.height);
    for (int y = 0; y < rgb.height; ++y)
        for (int x = 0; x < rgb.width; ++x) {
            const std::size_t p = std::size_t(y) * rgb.width + x;
            film.at(x, y).rgb = {rgb.at(p, 0), rgb.at(p, 1), rgb.at(p, 2)};
        }
    write_image(film, path, display);
}

}  // namespace glint
