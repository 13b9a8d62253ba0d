#include "image/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>
#include <system_error>

#include "base/error.h"
#include "image/atomic_write.h"
#include "image/temp_file.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

/// The OpenImageIO format that reads these bytes, told by their magic number.
std::string sniff_format(std::span<const unsigned char> b) {
    auto starts = [&](std::initializer_list<unsigned char> magic) {
        return b.size() >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin());
    };
    if (starts({0x89, 'P', 'N', 'G'})) return "png";
    if (starts({0xFF, 0xD8, 0xFF})) return "jpeg";
    if (starts({'R', 'I', 'F', 'F'}) && b.size() >= 12 && std::memcmp(&b[8], "WEBP", 4) == 0)
        return "webp";
    // ISO base media files (AVIF, HEIC): an "ftyp" box first, whose major brand names the kind.
    if (b.size() >= 12 && std::memcmp(&b[4], "ftyp", 4) == 0)
        for (const char* brand : {"avif", "avis", "heic", "heix", "mif1", "msf1"})
            if (std::memcmp(&b[8], brand, 4) == 0) return "heif";
    if (starts({0x76, 0x2F, 0x31, 0x01})) return "openexr";
    if (starts({'#', '?'})) return "hdr";
    if (starts({'B', 'M'})) return "bmp";
    if (starts({0xAB, 'K', 'T', 'X'}))
        throw Error("KTX2 (KHR_texture_basisu) images are not supported");
    throw Error("unrecognised image format");
}

/// Converts an ImageBuf of any channel count to RGBA float pixels: grey to R, G and B, a second
/// channel of two to alpha, alpha 1 when there is none. Each channel is read straight into its
/// place (strided), as a copy through a temporary buffer cost as much as the decode.
RgbaImage to_rgba(const ImageBuf& buf) {
    const ImageSpec& spec = buf.spec();
    RgbaImage out;
    out.width = spec.width;
    out.height = spec.height;
    const int n = spec.nchannels;
    out.pixels.assign(std::size_t(spec.width) * spec.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    // Channels [first, first + count) of the file into components [component, ...) of out.
    auto read = [&](int first, int count, int component) {
        OIIO::ROI roi = buf.roi();
        roi.chbegin = first;
        roi.chend = first + count;
        constexpr OIIO::stride_t texel = sizeof(glm::vec4);
        if (!buf.get_pixels(roi, TypeDesc::FLOAT, &out.pixels[0][component], texel,
                            texel * spec.width))
            throw Error("cannot read pixels: " + buf.geterror());
    };
    if (n >= 3) {
        read(0, std::min(n, 4), 0);
        return out;
    }
    read(0, 1, 0);
    if (n == 2) read(1, 1, 3);
    for (glm::vec4& p : out.pixels) p.g = p.b = p.r;
    return out;
}

/// Refuses images whose decoded size would be absurd before any pixel memory is allocated.
void check_size(const ImageSpec& spec) {
    constexpr long long max_pixels = 1LL << 28;  // 268 M pixels, 4 GiB as float RGBA.
    const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw Error("image size " + size + " is empty");
    if ((long long)spec.width * spec.height > max_pixels)
        throw Error("image size " + size + " is too large (more than " +
                    std::to_string(max_pixels) + " pixels)");
}

bool is_linear_format(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

/// Tone-mapped, sRGB-encoded colour; with display.alpha a fourth, straight (unassociated) alpha
/// channel as PNG stores it: the film's premultiplied colour is divided by alpha before the tone
/// curve, which must see the surface's own colour, not one darkened by partial coverage.
ImageBuf display_image(const Film& film, const DisplaySettings& display) {
    const int channels = display.alpha ? 4 : 3;
    ImageSpec spec(film.width(), film.height(), channels, TypeDesc::FLOAT);
    if (display.alpha) {
        spec.alpha_channel = 3;
        // The values are already straight: OIIO must not divide them by alpha again on write.
        spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    ImageBuf buf(spec);
    std::vector<float> data(std::size_t(film.width()) * film.height() * channels);
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const FilmPixel& px = film.at(x, y);
            float* p = &data[(std::size_t(y) * film.width() + x) * channels];
            glm::vec3 colour = px.rgb;
            if (display.alpha) {
                colour = px.alpha > 0.0f ? px.rgb / px.alpha : glm::vec3(0.0f);
                p[3] = std::clamp(px.alpha, 0.0f, 1.0f);  // Mitchell's lobes can overshoot.
            }
            const glm::vec3 c = tonemap(colour, display.exposure_ev, display.tonemap);
            p[0] = c.r, p[1] = c.g, p[2] = c.b;
        }
    buf.set_pixels(buf.roi(), TypeDesc::FLOAT, data.data());
    OIIO::ROI colour_channels = buf.roi();
    colour_channels.chend = 3;  // Alpha stays linear.
    if (!OIIO::ImageBufAlgo::colorconvert(buf, buf, "linear", "sRGB", false, "", "", nullptr,
                                          colour_channels))
        throw Error("sRGB conversion failed: " + buf.geterror());
    return buf;
}

/// Scene-linear RGBA, premultiplied as OpenEXR defines it, plus the AOVs.
ImageBuf linear_image(const Film& film) {
    constexpr int n = linear_channel_count;
    ImageSpec spec(film.width(), film.height(), n, TypeDesc::FLOAT);
    spec.channelnames = {"R",   "G",   "B",          "A",          "Z",          "N.X",
                         "N.Y", "N.Z", "albedo.R",   "albedo.G",   "albedo.B",   "P.X",
                         "P.Y", "P.Z", "variance.R", "variance.G", "variance.B", "samples"};
    spec.alpha_channel = 3;
    spec.z_channel = 4;
    spec.attribute("compression", "zip");
    // OpenImageIO stamps an EXR with the time of writing when it is given no DateTime (capDate),
    // and the same render would then never be the same bytes: a fixed stamp keeps it so.
    spec.attribute("DateTime", "1970:01:01 00:00:00");
    ImageBuf buf(spec);
    std::vector<float> data(std::size_t(film.width()) * film.height() * n);
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const FilmPixel& px = film.at(x, y);
            float* p = &data[(std::size_t(y) * film.width() + x) * n];
            const float values[n] = {px.rgb.r,      px.rgb.g,         px.rgb.b,      px.alpha,
                                     px.depth,      px.normal.x,      px.normal.y,   px.normal.z,
                                     px.albedo.r,   px.albedo.g,      px.albedo.b,   px.position.x,
                                     px.position.y, px.position.z,    px.variance.r, px.variance.g,
                                     px.variance.b, float(px.samples)};
            std::copy(values, values + n, p);
        }
    buf.set_pixels(buf.roi(), TypeDesc::FLOAT, data.data());
    return buf;
}

/// Sets the data window to the film's place in the frame, the display window to the frame.
void place_in_frame(ImageBuf& buf, const FrameInfo& frame) {
    const ImageSpec& spec = buf.spec();
    const int full_width = frame.full_width > 0 ? frame.full_width : spec.width;
    const int full_height = frame.full_height > 0 ? frame.full_height : spec.height;
    buf.set_origin(frame.x, frame.y);
    buf.set_full(0, full_width, 0, full_height, 0, 1);
    for (const auto& [name, value] : frame.attributes) buf.specmod().attribute(name, value);
}

/// The first line of a decoder's message, as "cannot decode image: ...".
Error decode_error(std::string msg, const std::string& format) {
    if (msg.empty()) msg = "unreadable " + format + " data";
    return Error("cannot decode image: " + msg.substr(0, msg.find('\n')));
}

/// The image an opened ImageInput holds, as float pixels in the file's channels.
ImageBuf read_opened(OIIO::ImageInput& input) {
    const ImageSpec spec = input.spec();
    check_size(spec);
    ImageBuf buf(ImageSpec(spec.width, spec.height, spec.nchannels, TypeDesc::FLOAT));
    if (!input.read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, buf.localpixels()))
        throw decode_error(input.geterror(), input.format_name());
    return buf;
}

/// Held while an image file is opened (its header read). OpenImageIO 2.4.7, Debian 12's, opens
/// JPEGs racily: two threads reading ICC profiles at once crash in decode_icc_profile (its
/// issue #3756), and the loader decodes a scene's images on several threads. Opening is a small
/// part of decoding; the pixels are still read in parallel.
std::mutex& open_lock() {
    static std::mutex lock;
    return lock;
}

/// Formats OpenImageIO reads from memory: PNG, JPEG, EXR, HDR, BMP.
ImageBuf decode_from_memory(std::span<const unsigned char> bytes, const std::string& format) {
    OIIO::Filesystem::IOMemReader reader(const_cast<unsigned char*>(bytes.data()), bytes.size());
    // OIIO 2.4's ImageInput::open(name, config, proxy) ignores the proxy for some formats; the
    // "oiio:ioproxy" configuration attribute is honoured by every reader that supports memory.
    auto input = OIIO::ImageInput::create(format, false, nullptr, &reader);
    ImageSpec config, opened;
    void* proxy = &reader;
    config.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy);
    // glTF alpha is straight (unassociated); OIIO would otherwise premultiply PNG colour by it.
    config.attribute("oiio:UnassociatedAlpha", 1);
    bool ok = false;
    if (input) {
        const std::lock_guard<std::mutex> hold(open_lock());
        ok = input->open("memory." + format, opened, config);
    }
    if (!ok) throw decode_error(input ? input->geterror() : OIIO::geterror(), format);
    return read_opened(*input);
}

/// AVIF and HEIC: OIIO 2.4's HEIF reader (libheif, with libdav1d / libaom for AV1) opens only
/// files, not an IOProxy, so the bytes (from a GLB, a data URI or a file tinygltf already read)
/// go through a private temporary file that is removed as soon as the pixels are read. libheif
/// returns straight alpha, as glTF wants.
ImageBuf decode_from_temp_file(std::span<const unsigned char> bytes) {
    const TempFile file(bytes, ".heif");
    auto input = OIIO::ImageInput::create("heif");
    ImageSpec config, opened;
    config.attribute("oiio:UnassociatedAlpha", 1);
    bool ok = false;
    if (input) {
        const std::lock_guard<std::mutex> hold(open_lock());
        ok = input->open(file.path().string(), opened, config);
    }
    if (!ok) {
        // libheif's messages are about the data; the temporary name would only confuse.
        std::string msg = input ? input->geterror() : OIIO::geterror();
        if (const auto at = msg.find(file.path().string()); at != std::string::npos)
            msg.replace(at, file.path().string().size(), "the image");
        throw decode_error(msg, "AVIF/HEIF");
    }
    return read_opened(*input);
}

/// WebP through OpenImageIO, whose 2.4 reader premultiplies colour by alpha in 8 bits whatever
/// it is asked; glTF's alpha is straight, so it is divided out again and rounded to the 8-bit
/// level it came from. Colour is then exact to about 255 / (2 alpha) levels, and lost (black)
/// under zero alpha: the price of one image library for every format.
ImageBuf decode_webp(std::span<const unsigned char> bytes) {
    ImageBuf buf = decode_from_memory(bytes, "webp");
    if (buf.spec().nchannels != 4) return buf;
    float* p = static_cast<float*>(buf.localpixels());
    const std::size_t texels = std::size_t(buf.spec().width) * std::size_t(buf.spec().height);
    for (std::size_t i = 0; i < texels; ++i, p += 4) {
        const float alpha = p[3];
        for (int c = 0; c < 3; ++c)
            p[c] =
                alpha > 0.0f ? std::min(std::round(255.0f * p[c] / alpha), 255.0f) / 255.0f : 0.0f;
    }
    return buf;
}

}  // namespace

std::string image_library_version() {
    const int v = OIIO::openimageio_version();  // 10000 major + 100 minor + patch.
    return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
           std::to_string(v % 100);
}

RgbaImage decode_image(std::span<const unsigned char> bytes, bool srgb) {
    const std::string format = sniff_format(bytes);
    ImageBuf buf = format == "webp"   ? decode_webp(bytes)
                   : format == "heif" ? decode_from_temp_file(bytes)
                                      : decode_from_memory(bytes, format);
    if (srgb) {
        // Only the colour channels are encoded; alpha is linear and not premultiplied in glTF.
        const int colour = std::min(buf.spec().nchannels, 3);
        OIIO::ROI roi = buf.roi();
        roi.chbegin = 0;
        roi.chend = colour == 2 ? 1 : colour;
        if (!OIIO::ImageBufAlgo::colorconvert(buf, buf, "sRGB", "linear", false, "", "", nullptr,
                                              roi))
            throw Error("sRGB decoding failed: " + buf.geterror());
    }
    return to_rgba(buf);
}

RgbaImage read_image(const fs::path& path) {
    auto input = [&] {
        const std::lock_guard<std::mutex> hold(open_lock());
        return OIIO::ImageInput::open(path.string());
    }();
    if (!input) {
        std::string msg = OIIO::geterror();
        throw Error(path.string() + ": cannot read image: " + msg.substr(0, msg.find('\n')));
    }
    check_size(input->spec());
    input->close();
    ImageBuf buf(path.string());
    if (!buf.read(0, 0, true, TypeDesc::FLOAT))
        throw Error(path.string() + ": cannot read image: " + buf.geterror());
    return to_rgba(buf);
}

bool can_write_image(const fs::path& path) {
    if (path.extension().empty()) return false;
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::geterror();  // Clear the "no plugin" message so it does not leak into later errors.
    return out != nullptr;
}

void write_image(const Film& film, const fs::path& path, const DisplaySettings& display,
                 const FrameInfo& frame) {
    if (is_linear_format(path)) {
        ImageBuf buf = linear_image(film);
        place_in_frame(buf, frame);
        write_atomically(buf, path, TypeDesc::FLOAT);
    } else
        write_atomically(display_image(film, display), path, TypeDesc::UINT8);
}

}  // namespace glint
