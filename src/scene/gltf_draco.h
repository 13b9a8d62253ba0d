#pragma once

// Internal to the glTF loader: KHR_draco_mesh_compression, decoded with Google's Draco library.

#include <tiny_gltf.h>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace glint::gltf {

/// A Draco primitive's indices accessor, which the file declares without a bufferView.
struct DracoIndices {
    int mesh = -1, primitive = -1, accessor = -1;
};

/// tinygltf refuses an indices accessor without a bufferView, which is how every indexed Draco
/// primitive is written, so it is given the document without those primitives' "indices":
/// they are erased from `doc` and returned, to be put back by decode_draco.
std::vector<DracoIndices> hide_draco_indices(nlohmann::json& doc);

/// Decodes every KHR_draco_mesh_compression primitive of `model` into new buffers and points
/// its accessors at them (in the component types the accessors declare), then restores its
/// indices accessor from `hidden`: after this the model reads as if it had never been
/// compressed. Decoded counts must match the accessors' and values their min/max. Throws the
/// one-line Error "<name>: mesh M primitive P: ..." otherwise.
void decode_draco(const std::string& name, tinygltf::Model& model,
                  const std::vector<DracoIndices>& hidden);

}  // namespace glint::gltf
