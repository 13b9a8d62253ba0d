#pragma once

// Internal to the glTF loader: EXT_meshopt_compression and KHR_meshopt_compression, decoded with
// meshoptimizer.

#include <tiny_gltf.h>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace glint::gltf {

/// A buffer the extension marks as a fallback ("fallback": true): the file holds no bytes for
/// it; they come from decoding the compressed views that point into it.
struct MeshoptFallback {
    int buffer = -1;
    uint64_t byte_length = 0;  ///< As the file declares it.
    std::string extension;     ///< Which of the two extensions marked it.
};

/// tinygltf cannot read a buffer without data (in a GLB it would even take the BIN chunk's
/// bytes for it), so each fallback buffer of `doc` becomes a 1-byte data URI. Returns them, for
/// decode_meshopt; empty when the file has none, and then `doc` is unchanged.
std::vector<MeshoptFallback> stub_meshopt_fallbacks(nlohmann::json& doc);

/// Decodes every compressed view that points into a fallback buffer into that buffer (views in
/// parallel), so that the model then reads as if it had never been compressed. Views whose
/// uncompressed data the file does hold are read from it as they are. Checks every view's
/// fields before decoding anything, and never allocates more than the compressed bytes can
/// decode to. Throws the one-line Error "<name>: bufferView V: EXT_...: ..." otherwise.
void decode_meshopt(const std::string& name, tinygltf::Model& model,
                    const std::vector<MeshoptFallback>& fallbacks);

}  // namespace glint::gltf
