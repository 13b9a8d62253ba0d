#include "image/image_io.h"

#include <gtest/gtest.h>
#include <chrono>
#include <iterator>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "base/error.h"
#include "test_output_dir.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
    return test_scratch_dir("image_io");
}

Film gradient_film() {
    Film film(8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            FilmPixel& p = film.at(x, y);
            p.rgb = {x / 8.0f, y / 4.0f, 0.5f};
            p.alpha = x < 4 ? 1.0f : 0.0f;
            p.depth = x < 4 ? float(x + 1) : std::numeric_limits<float>::infinity();
            p.normal = {0, 0, 1};
            p.albedo = {0.1f, 0.2f, 0.3f};
            p.position = {float(x), float(y), -2.0f};
            p.variance = {0.01f * x, 0.02f, 0.03f};
            p.samples = uint32_t(10 + x);
        }
    return film;
}

TEST(ImageIo, ExrHoldsLinearRgbaAndTheAovChannels) {
    const fs::path out = temp_dir() / "aov.exr";
    write_image(gradient_film(), out, {});
    auto in = OIIO::ImageInput::open(out.string());
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
    std::sort(names.begin(), names.end());
    const std::vector<std::string> expected{
        "A",        "B",        "G",       "N.X",        "N.Y",        "N.Z",
        "P.X",      "P.Y",      "P.Z",     "R",          "Z",          "albedo.B",
        "albedo.G", "albedo.R", "samples", "variance.B", "variance.G", "variance.R"};
    EXPECT_EQ(names, expected);
    std::vector<float> px(spec.width * spec.height * spec.nchannels);
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    auto channel = [&](const char* name, int x, int y) {
        const int c = spec.channelindex(name);
        return px[(y * spec.width + x) * spec.nchannels + c];
    };
    EXPECT_FLOAT_EQ(channel("R", 3, 1), 3 / 8.0f);  // Linear, unchanged by any tone curve.
    EXPECT_FLOAT_EQ(channel("G", 3, 1), 0.25f);
    EXPECT_FLOAT_EQ(channel("Z", 2, 0), 3.0f);
    EXPECT_TRUE(std::isinf(channel("Z", 6, 0)));
    EXPECT_FLOAT_EQ(channel("A", 6, 0), 0.0f);
    EXPECT_FLOAT_EQ(channel("albedo.B", 0, 0), 0.3f);
    EXPECT_FLOAT_EQ(channel("N.Z", 0, 0), 1.0f);
    EXPECT_FLOAT_EQ(channel("P.X", 5, 2), 5.0f);
    EXPECT_FLOAT_EQ(channel("P.Y", 5, 2), 2.0f);
    EXPECT_FLOAT_EQ(channel("P.Z", 5, 2), -2.0f);
    EXPECT_FLOAT_EQ(channel("variance.R", 3, 0), 0.03f);
    EXPECT_FLOAT_EQ(channel("variance.B", 3, 0), 0.03f);
    EXPECT_FLOAT_EQ(channel("samples", 7, 3), 17.0f);
}

TEST(ImageIo, TheSameFilmIsTheSameBytes) {
    // No time of writing in the file: an EXR (OpenImageIO would stamp one) or a PNG.
    for (const char* ext : {".exr", ".png"}) {
        const fs::path a = temp_dir() / (std::string("same_a") + ext);
        const fs::path b = temp_dir() / (std::string("same_b") + ext);
        write_image(gradient_film(), a, {});
        std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // Another second.
        write_image(gradient_film(), b, {});
        auto bytes = [](const fs::path& p) {
            std::ifstream in(p, std::ios::binary);
            return std::string(std::istreambuf_iterator<char>(in), {});
        };
        EXPECT_EQ(bytes(a), bytes(b)) << ext;
    }
}

TEST(ImageIo, PngIsSrgbEncoded8Bit) {
    const fs::path out = temp_dir() / "srgb.png";
    Film film(2, 1);
    film.at(0, 0).rgb = glm::vec3(0.2158605f);  // The sRGB decode of 128 / 255.
    film.at(1, 0).rgb = glm::vec3(1.0f);
    write_image(film, out, {0.0f, Tonemap::none});
    auto in = OIIO::ImageInput::open(out.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
    unsigned char px[6];
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px));
    EXPECT_EQ(px[0], 128);
    EXPECT_EQ(px[3], 255);
}

TEST(ImageIo, FailedWriteLeavesTheOldFileAndNoTemporary) {
    const fs::path dir = temp_dir() / "readonly";
    fs::create_directories(dir);
    const fs::path out = dir / "keep.png";
    { std::ofstream(out) << "previous"; }
    // A path inside a missing folder cannot be written; nothing may appear or change.
    EXPECT_THROW(write_image(gradient_film(), dir / "missing" / "x.png", {}), Error);
    EXPECT_FALSE(fs::exists(dir / "missing"));
    std::ifstream in(out);
    std::string content;
    in >> content;
    EXPECT_EQ(content, "previous");
    for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "keep.png");
}

TEST(ImageIo, DecodesSrgbTexturesToLinear) {
    // Write an 8-bit PNG through the PNG path, read its bytes back as a texture.
    const fs::path out = temp_dir() / "tex.png";
    Film film(1, 1);
    film.at(0, 0).rgb = glm::vec3(0.2158605f);
    write_image(film, out, {0.0f, Tonemap::none});
    std::ifstream f(out, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), {});
    const RgbaImage srgb = decode_image(bytes, true);
    const RgbaImage raw = decode_image(bytes, false);
    ASSERT_EQ(srgb.width, 1);
    EXPECT_NEAR(raw.pixels[0].r, 128 / 255.0f, 1e-6f);
    EXPECT_NEAR(srgb.pixels[0].r, 0.2158605f, 1e-4f);
    EXPECT_EQ(srgb.pixels[0].a, 1.0f);
    EXPECT_THROW(decode_image(std::vector<unsigned char>{1, 2, 3, 4, 5}, true), Error);
}

TEST(ImageIo, TextureAlphaStaysStraight) {
    // White at alpha 128: glTF colour is not premultiplied, so it must decode as white.
    const fs::path png = temp_dir() / "half_alpha.png";
    {
        auto out = OIIO::ImageOutput::create(png.string());
        ASSERT_TRUE(out);
        const unsigned char px[4] = {255, 255, 255, 128};
        ASSERT_TRUE(out->open(png.string(), OIIO::ImageSpec(1, 1, 4, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px));
        out->close();
    }
    std::ifstream f(png, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), {});
    const RgbaImage img = decode_image(bytes, true);
    EXPECT_NEAR(img.pixels[0].r, 1.0f, 1e-6f);
    EXPECT_NEAR(img.pixels[0].a, 128 / 255.0f, 1e-6f);
}

/// A small ICC profile of our own: the 128-byte header (an RGB display profile, version 4.3)
/// and `tags` tags with made-up signatures unique to `seed`, all pointing at one white point.
/// OpenImageIO 2.4.7 looked each signature up in a static map that a lookup of an unknown one
/// inserted into, so two threads decoding new signatures at once corrupted it.
std::vector<unsigned char> icc_profile(int seed, int tags) {
    const std::size_t data = 128 + 4 + 12 * std::size_t(tags);
    std::vector<unsigned char> p(data + 20, 0);
    auto put32 = [&](std::size_t at, uint32_t v) {
        for (int i = 0; i < 4; ++i) p[at + i] = static_cast<unsigned char>(v >> (24 - 8 * i));
    };
    auto put4 = [&](std::size_t at, const char* tag) { std::memcpy(&p[at], tag, 4); };
    put32(0, uint32_t(p.size()));
    put4(4, "none");
    put32(8, 0x04300000);
    put4(12, "mntr");
    put4(16, "RGB ");
    put4(20, "XYZ ");
    put4(36, "acsp");
    put32(68, 0xF6D6), put32(72, 0x10000), put32(76, 0xD32D);  // D50, s15Fixed16.
    put32(128, uint32_t(tags));
    for (int t = 0; t < tags; ++t) {
        const std::size_t entry = 132 + 12 * std::size_t(t);
        const int id = seed * tags + t;
        const char signature[4] = {'g', char('a' + id / 676 % 26), char('a' + id / 26 % 26),
                                   char('a' + id % 26)};
        std::memcpy(&p[entry], signature, 4);
        put32(entry + 4, uint32_t(data)), put32(entry + 8, 20);
    }
    put4(data, "XYZ ");
    put32(data + 8, 0xF6D6), put32(data + 12, 0x10000), put32(data + 16, 0xD32D);
    return p;
}

/// An 8x8 grey JPEG carrying `icc`.
std::vector<unsigned char> jpeg_with_profile(const std::vector<unsigned char>& icc,
                                             const fs::path& path) {
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(8, 8, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, int(icc.size())),
                   icc.data());
    const std::vector<unsigned char> px(8 * 8 * 3, 90);
    if (!out || !out->open(path.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, px.data()) || !out->close())
        return {};
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

TEST(ImageIo, JpegsWithIccProfilesDecodeOnManyThreadsAtOnce) {
    // OpenImageIO 2.4.7 crashes when two threads open JPEGs with ICC profiles at once, and the
    // loader's threads decode a scene's images so (TransmissionTest crashed 2 renders of 30).
    constexpr int threads = 4, files = 48;
    std::vector<std::vector<unsigned char>> jpegs;
    for (int i = 0; i < files; ++i) {
        jpegs.push_back(jpeg_with_profile(icc_profile(i, 24), temp_dir() / "icc.jpg"));
        ASSERT_FALSE(jpegs.back().empty());
    }
    const std::vector<glm::vec4> expected = decode_image(jpegs[0], true).pixels;
    ASSERT_EQ(expected.size(), 64u);
    std::vector<int> wrong(threads, 0);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int i = 0; i < files; ++i)
                if (decode_image(jpegs[std::size_t((i + t * 7) % files)], true).pixels != expected)
                    ++wrong[std::size_t(t)];
        });
    for (std::thread& t : pool) t.join();
    for (int t = 0; t < threads; ++t) EXPECT_EQ(wrong[std::size_t(t)], 0) << "thread " << t;
}

TEST(ImageIo, TransparentPngHasStraightAlpha) {
    // The film is premultiplied (0.1 at coverage 0.5 is a surface of 0.2); PNG stores 0.2.
    const fs::path out = temp_dir() / "straight.png";
    Film film(2, 1);
    film.at(0, 0).rgb = glm::vec3(0.1f);
    film.at(0, 0).alpha = 0.5f;
    write_image(film, out, {0.0f, Tonemap::none, true});
    std::ifstream f(out, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(f)), {});
    const RgbaImage raw = decode_image(bytes, false);
    // sRGB(0.2) = 1.055 * 0.2^(1/2.4) - 0.055 = 0.4848, i.e. 124 of 255.
    EXPECT_NEAR(raw.pixels[0].r * 255.0f, 124.0f, 0.5f);
    EXPECT_NEAR(raw.pixels[0].a * 255.0f, 128.0f, 0.5f);
    EXPECT_EQ(raw.pixels[1].a, 0.0f);
    EXPECT_EQ(raw.pixels[1].r, 0.0f);
    // Without alpha the PNG stays RGB.
    write_image(film, out, {0.0f, Tonemap::none, false});
    auto in = OIIO::ImageInput::open(out.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().nchannels, 3);
}

std::vector<unsigned char> texture_fixture(const std::string& name) {
    std::ifstream f(fs::path(GLINT_SOURCE_DIR) / "tests" / "data" / "gltf" / name,
                    std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

TEST(ImageIo, LosslessWebpComesBackWithStraightAlpha) {
    // Texels (200,100,50,128) (10,250,90,64) (30,60,90,0) (255,255,255,255), as WebP
    // (cwebp -lossless -exact). OpenImageIO hands them back premultiplied in 8 bits, as
    // (100,50,25) for the first: glint divides alpha out again, to within 255 / (2 alpha) levels
    // of the original colour (199 here), and colour under zero alpha is lost.
    const std::vector<unsigned char> webp = texture_fixture("tex_semi_2x2.webp");
    const RgbaImage raw = decode_image(webp, false);
    ASSERT_EQ(raw.width, 2);
    ASSERT_EQ(raw.height, 2);
    const glm::vec4 bytes[4] = {
        {200, 100, 50, 128}, {10, 250, 90, 64}, {30, 60, 90, 0}, {255, 255, 255, 255}};
    for (int i = 0; i < 4; ++i) {
        const float a = bytes[i].a;
        EXPECT_EQ(raw.pixels[std::size_t(i)].a * 255.0f, a) << i;
        for (int c = 0; c < 3; ++c) {
            const float got = raw.pixels[std::size_t(i)][c] * 255.0f;
            EXPECT_EQ(got, std::round(got)) << "an 8-bit level: " << i << " " << c;
            if (a == 0)
                EXPECT_EQ(got, 0.0f) << i;
            else
                EXPECT_NEAR(got, bytes[i][c], 0.5f * 255.0f / a + 0.5f) << i << " " << c;
        }
    }
    // The opaque texel is exact, and sRGB decoding leaves alpha alone.
    EXPECT_EQ(raw.pixels[3], glm::vec4(1.0f));
    const RgbaImage srgb = decode_image(webp, true);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(srgb.pixels[i].a, raw.pixels[i].a) << i;
}

TEST(ImageIo, CorruptWebpThrows) {
    std::vector<unsigned char> webp = texture_fixture("tex_semi_2x2.webp");
    webp.resize(webp.size() - 20);
    EXPECT_THROW(decode_image(webp, true), Error);
    EXPECT_THROW(decode_image(std::vector<unsigned char>{'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'E',
                                                         'B', 'P', 'V', 'P', '8', 'L'},
                              true),
                 Error);
}

TEST(ImageIo, AvifDecodesThroughATemporaryFileThatIsRemoved) {
    // OIIO's HEIF reader needs a file; TMPDIR says where it goes (one process per test).
    const fs::path tmp = temp_dir();
    const char* old = std::getenv("TMPDIR");
    const std::string saved = old ? old : "";
    setenv("TMPDIR", tmp.c_str(), 1);
    // Grey texels 200, 50, 100, 255 with alpha 128, 64, 0, 255, AVIF at quality 100.
    const std::vector<unsigned char> avif = texture_fixture("tex_grey_2x2.avif");
    const RgbaImage raw = decode_image(avif, false);
    ASSERT_EQ(raw.width, 2);
    ASSERT_EQ(raw.height, 2);
    const glm::vec4 expected[4] = {
        {200, 200, 200, 128}, {50, 50, 50, 64}, {100, 100, 100, 0}, {255, 255, 255, 255}};
    for (int i = 0; i < 4; ++i)
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(raw.pixels[i][c] * 255.0f, expected[i][c], 2.0f) << i << " " << c;
    std::vector<unsigned char> cut(avif.begin(), avif.begin() + avif.size() / 2);
    EXPECT_THROW(decode_image(cut, false), Error);
    if (old)
        setenv("TMPDIR", saved.c_str(), 1);
    else
        unsetenv("TMPDIR");
    EXPECT_TRUE(fs::is_empty(tmp)) << fs::directory_iterator(tmp)->path();
}

TEST(ImageIo, KnowsWhichFormatsItCanWrite) {
    EXPECT_TRUE(can_write_image("a.png"));
    EXPECT_TRUE(can_write_image("a.exr"));
    EXPECT_FALSE(can_write_image("a.gltf"));
    EXPECT_FALSE(can_write_image("noext"));
}

}  // namespace
}  // namespace glint
