#include "scene/gltf_file.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "base/error.h"
#include "scene/gltf_animation_pointer.h"
#include "scene/gltf_draco.h"
#include "scene/gltf_extensions.h"
#include "scene/gltf_meshopt.h"

namespace glint::gltf {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t json_chunk = 0x4E4F534A;  // "JSON", little-endian.
constexpr uint32_t bin_chunk = 0x004E4942;   // "BIN\0".

/// tinygltf image callback: keep the encoded bytes, so that decoding happens in image_io with
/// OpenImageIO (one library for every image) and only for images a material really uses.
/// An image stored in a bufferView is left empty and read from it when used, with its bounds
/// checked: tinygltf 2.8 passes the bufferView's offset and length unchecked against its buffer.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0) image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

/// The first line of a tinygltf message, without its trailing newline or the JSON library's
/// "[json.exception.parse_error.101] " tag.
std::string first_line(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    if (line.rfind("[json.exception.", 0) == 0 && line.find("] ") != std::string::npos)
        line.erase(0, line.find("] ") + 2);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    return line;
}

/// tinygltf warns, in two lines, about every external image it cannot open; the materials
/// report the images they use themselves, once each, so these lines are dropped.
bool is_image_file_warning(const std::string& line) {
    for (const char* prefix :
         {"File not found : ", "File is empty : ", "File read error : ",
          "Failed to load external 'uri' for image[", "Image data is empty for image["})
        if (line.rfind(prefix, 0) == 0) return true;
    return false;
}

uint32_t read_u32(const std::vector<unsigned char>& b, uint64_t at) {
    return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 |
           uint32_t(b[at + 3]) << 24;
}

std::string hex(uint32_t v) {
    char s[16];
    std::snprintf(s, sizeof s, "0x%08X", unsigned(v));
    return s;
}

/// Up to four bytes as text, with anything unprintable as \xNN.
std::string printable(const std::vector<unsigned char>& b) {
    std::string out;
    for (std::size_t i = 0; i < std::min<std::size_t>(b.size(), 4); ++i) {
        char s[8];
        std::snprintf(s, sizeof s, std::isprint(b[i]) ? "%c" : "\\x%02X", unsigned(b[i]));
        out += s;
    }
    return out;
}

bool has_glb_extension(const fs::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".glb";
}

std::vector<unsigned char> read_bytes(const fs::path& file) {
    std::error_code ec;
    if (!fs::exists(file, ec)) throw Error(file.string() + ": no such file");
    if (fs::is_directory(file, ec))
        throw Error(file.string() + ": is a directory, not a glTF file");
    std::ifstream in(file, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw Error(file.string() + ": cannot read the file");
    return bytes;
}

/// Checks the GLB header and its JSON and BIN chunks (glTF 2.0 section 4.4) and returns the
/// GLB's length. tinygltf 2.8 checks less: it accepts a BIN chunk that ends up to 8 bytes past
/// the end of the file (its bound leaves out the chunk's own header) and reads those bytes, and
/// it reports most other problems only as "Invalid glTF binary.".
uint32_t check_glb(const std::string& name, const std::vector<unsigned char>& b,
                   std::vector<std::string>& warnings) {
    auto fail = [&](const std::string& what) { throw Error(name + ": " + what); };
    const std::string size = std::to_string(b.size());
    if (b.size() < 12)
        fail("GLB header: the file has " + size + " bytes, fewer than the 12-byte header");
    if (const uint32_t version = read_u32(b, 4); version != 2)
        fail("GLB header: version " + std::to_string(version) + " is not supported (expected 2)");
    const uint32_t length = read_u32(b, 8);
    const std::string end = " run past the end of the file (" + std::to_string(length) + " bytes)";
    if (length > b.size())
        fail("GLB header: length " + std::to_string(length) + " bytes, but the file has only " +
             size + " (truncated)");
    if (length < b.size())
        warnings.push_back(name + ": GLB header: length " + std::to_string(length) +
                           " bytes; the " + std::to_string(b.size() - length) +
                           " bytes after it are ignored");

    if (length < 20) fail("GLB chunk 0 (JSON): missing, the file ends at byte " + size);
    const uint32_t json_length = read_u32(b, 12);
    if (const uint32_t type = read_u32(b, 16); type != json_chunk)
        fail("GLB chunk 0: type " + hex(type) + ", expected JSON (" + hex(json_chunk) + ")");
    if (json_length == 0) fail("GLB chunk 0 (JSON): empty");
    if (20 + uint64_t(json_length) > length)
        fail("GLB chunk 0 (JSON): " + std::to_string(json_length) + " bytes from byte 20" + end);
    if (json_length % 4 != 0)
        fail("GLB chunk 0 (JSON): length " + std::to_string(json_length) +
             " is not a multiple of 4");

    // The BIN chunk is optional; later chunks of other types are ignored, as glTF asks.
    const uint64_t at = 20 + uint64_t(json_length);
    if (at == length) return length;
    const std::string hint =
        "; is the JSON chunk's length (" + std::to_string(json_length) + ") right?";
    if (length - at < 8)
        fail("GLB chunk 1: " + std::to_string(length - at) +
             " bytes after the JSON chunk, too few for a chunk header" + hint);
    const uint32_t bin_length = read_u32(b, at);
    if (const uint32_t type = read_u32(b, at + 4); type != bin_chunk)
        fail("GLB chunk 1: type " + hex(type) + " at byte " + std::to_string(at) +
             ", expected BIN (" + hex(bin_chunk) + ")" + hint);
    if (bin_length == 0) fail("GLB chunk 1 (BIN): empty (an empty BIN chunk must be left out)");
    if (at + 8 + bin_length > length)
        fail("GLB chunk 1 (BIN): " + std::to_string(bin_length) + " bytes from byte " +
             std::to_string(at + 8) + end);
    if (bin_length % 4 != 0)
        fail("GLB chunk 1 (BIN): length " + std::to_string(bin_length) + " is not a multiple of 4");
    return length;
}

/// Whether the bytes can be glTF JSON: an object after an optional UTF-8 BOM and white space.
/// Otherwise throws, naming the bad magic for a .glb file.
void check_json_start(const fs::path& file, const std::vector<unsigned char>& b) {
    const std::string name = file.string();
    std::size_t i = b.size() >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF ? 3 : 0;
    while (i < b.size() && std::isspace(b[i])) ++i;
    if (b.empty()) throw Error(name + ": the file is empty");
    if (i < b.size() && b[i] == '{') return;
    if (has_glb_extension(file))
        throw Error(name + ": GLB header: magic '" + printable(b) + "', expected 'glTF'");
    throw Error(name +
                ": not a glTF file: it starts neither with '{' (JSON) nor with 'glTF' (GLB)");
}

/// The file with its JSON replaced by `json`: the text itself, or for a GLB the header and the
/// JSON chunk rewritten (padded with spaces to 4 bytes, as GLB asks) before the chunks after it.
std::vector<unsigned char> replace_json(const std::vector<unsigned char>& bytes, uint32_t length,
                                        bool glb, std::string json) {
    if (!glb) return {json.begin(), json.end()};
    while (json.size() % 4) json.push_back(' ');
    const std::size_t old_end = 20 + std::size_t(read_u32(bytes, 12));
    std::vector<unsigned char> out(bytes.begin(), bytes.begin() + 20);
    out.insert(out.end(), json.begin(), json.end());
    out.insert(out.end(), bytes.begin() + std::ptrdiff_t(old_end), bytes.begin() + length);
    auto put_u32 = [&](std::size_t at, uint32_t v) {
        for (int i = 0; i < 4; ++i) out[at + std::size_t(i)] = uint8_t(v >> (8 * i));
    };
    put_u32(8, uint32_t(out.size()));
    put_u32(12, uint32_t(json.size()));
    return out;
}

/// The file's bytes, checked as a GLB container or as the start of JSON text.
struct GltfBytes {
    std::vector<unsigned char> bytes;
    bool glb = false;
    uint32_t length = 0;  ///< Of the glTF data: the GLB header's, or the whole JSON file.

    std::string_view json() const {
        const std::size_t at = glb ? 20 : 0;
        const std::size_t size = glb ? read_u32(bytes, 12) : length;
        return {reinterpret_cast<const char*>(bytes.data()) + at, size};
    }
};

GltfBytes read_container(const fs::path& file, std::vector<std::string>& warnings) {
    GltfBytes in;
    in.bytes = read_bytes(file);
    in.glb = in.bytes.size() >= 4 && std::equal(in.bytes.begin(), in.bytes.begin() + 4, "glTF");
    if (in.glb) {
        in.length = check_glb(file.string(), in.bytes, warnings);
    } else {
        check_json_start(file, in.bytes);
        if (in.bytes.size() > std::numeric_limits<uint32_t>::max())
            throw Error(file.string() + ": the file is larger than 4 GiB");
        in.length = uint32_t(in.bytes.size());
    }
    return in;
}

/// The JSON document, or a discarded value when it does not parse (tinygltf then reports why).
nlohmann::json parse_json(std::string_view text) {
    return nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
}

/// The bytes of base64 text, or nothing when a character is not base64 (RFC 4648; padding and
/// anything after it ignored).
std::vector<unsigned char> base64_bytes(std::string_view text) {
    std::vector<unsigned char> out;
    out.reserve(text.size() / 4 * 3);
    uint32_t bits = 0;
    int count = 0;
    for (const char c : text) {
        int v;
        if (c >= 'A' && c <= 'Z')
            v = c - 'A';
        else if (c >= 'a' && c <= 'z')
            v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
            v = c - '0' + 52;
        else if (c == '+' || c == '/')
            v = c == '+' ? 62 : 63;
        else if (c == '=')
            break;
        else
            return {};
        bits = bits << 6 | uint32_t(v);
        if ((count += 6) >= 8) out.push_back((unsigned char)(bits >> (count -= 8)));
    }
    return out;
}

/// tinygltf 2.8 decodes the data URIs of PNG, JPEG, BMP and GIF images only, and takes any other
/// (data:image/webp;base64,..., data:image/avif;...) for a file name: glint decodes those.
void decode_other_data_uris(tinygltf::Model& model) {
    constexpr std::string_view base64 = ";base64,";
    for (tinygltf::Image& img : model.images) {
        if (!img.image.empty() || img.uri.rfind("data:", 0) != 0) continue;
        if (const std::size_t at = img.uri.find(base64); at != std::string::npos)
            img.image = base64_bytes(std::string_view(img.uri).substr(at + base64.size()));
    }
}

}  // namespace

tinygltf::Model read_model(const fs::path& file, std::vector<std::string>& warnings,
                           std::vector<ExtensionUse>* declared) {
    const std::string name = file.string();
    const GltfBytes in = read_container(file, warnings);

    // What only the JSON says is handled before tinygltf reads any buffer: unsupported required
    // extensions are refused, and the compression extensions' JSON is made readable to it (Draco
    // primitives' indices accessors have no bufferView, meshopt fallback buffers no data).
    // Files that mention no extension skip the extra parse.
    std::vector<DracoIndices> hidden;
    std::vector<MeshoptFallback> fallbacks;
    std::vector<unsigned char> patched;
    if (in.json().find("\"extensions") != std::string_view::npos) {
        nlohmann::json doc = parse_json(in.json());
        if (!doc.is_discarded()) {
            const std::vector<ExtensionUse> extensions = declared_extensions(doc);
            check_required_extensions(name, extensions);
            if (declared) *declared = extensions;
            hidden = hide_draco_indices(doc);
            fallbacks = stub_meshopt_fallbacks(doc);
            const bool pointers = keep_pointer_channels(doc);
            if (!hidden.empty() || !fallbacks.empty() || pointers)
                patched = replace_json(in.bytes, in.length, in.glb, doc.dump());
        }
    }
    const std::vector<unsigned char>& input = patched.empty() ? in.bytes : patched;
    const uint32_t input_length = patched.empty() ? in.length : uint32_t(patched.size());

    tinygltf::TinyGLTF reader;
    reader.SetImageLoader(keep_encoded_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const std::string base_dir = file.parent_path().string();
    const bool ok = in.glb ? reader.LoadBinaryFromMemory(&model, &err, &warn, input.data(),
                                                         input_length, base_dir)
                           : reader.LoadASCIIFromString(&model, &err, &warn,
                                                        reinterpret_cast<const char*>(input.data()),
                                                        input_length, base_dir);
    // tinygltf 2.8 requires a skin's inverseBindMatrices, which glTF does not (identity when
    // absent): it reports the missing property, then reads the skin anyway with -1.
    for (const std::string missing = "'inverseBindMatrices' property is missing in Skin.\n";
         err.find(missing) != std::string::npos;)
        err.erase(err.find(missing), missing.size());
    if (!ok || !err.empty()) {
        std::string msg = first_line(err);
        throw Error(name + ": " + (msg.empty() ? "not a valid glTF file" : msg));
    }
    decode_meshopt(name, model, fallbacks);
    decode_draco(name, model, hidden);
    decode_other_data_uris(model);
    std::istringstream lines(warn);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty() && !is_image_file_warning(line)) warnings.push_back(name + ": " + line);
    return model;
}

}  // namespace glint::gltf

namespace glint {

std::vector<ExtensionUse> gltf_extensions(const std::filesystem::path& file) {
    std::vector<std::string> ignored;
    const gltf::GltfBytes in = gltf::read_container(file, ignored);
    const nlohmann::json doc = gltf::parse_json(in.json());
    if (doc.is_discarded()) throw Error(file.string() + ": the JSON does not parse");
    return gltf::declared_extensions(doc);
}

}  // namespace glint
