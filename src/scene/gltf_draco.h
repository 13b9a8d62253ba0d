#pragma once

// Internal to the glTF loader: KHR_draco_mesh_compression, decoded with Google's Draco library.

#include <tiny_gltf.h>
#include <string>
#include <string_view>
#include <vector>

namespace glint::gltf {

/// A Draco primitive's indices accessor, which the file declares without a bufferView.
struct DracoIndices {
    int mesh = -1, primitive = -1, accessor = -1;
};

/// tinygltf refuses an indices accessor without a bufferView, which is how every indexed Draco
/// primitive is written, so the JSON is given to it without those primitives' "indices" (they
/// are returned, to be put back by decode_draco). `json` is the file's JSON text; returns the
/// text to parse instead, or an empty string when no primitive uses the extension (then nothing
/// changes, and JSON that cannot be read is left to tinygltf to report).
std::string hide_draco_indices(std::string_view json, std::vector<DracoIndices>& hidden);

/// Decodes every KHR_draco_mesh_compression primitive of `model` into new buffers and points
/// its accessors at them (in the component types the accessors declare), then restores its
/// indices accessor from `hidden`: after this the model reads as if it had never been
/// compressed. Decoded counts must match the accessors' and values their min/max. Throws the
/// one-line Error "<name>: mesh M primitive P: ..." otherwise.
void decode_draco(const std::string& name, tinygltf::Model& model,
                  const std::vector<DracoIndices>& hidden);

}  // namespace glint::gltf
