#pragma once

// Internal to the glTF loader: which component types each vertex attribute may have, in core
// glTF 2.0 (§3.7.2.1) and with KHR_mesh_quantization.

#include "scene/gltf_context.h"

namespace glint::gltf {

/// Checks the componentType (and normalized flag) of every POSITION, NORMAL, TANGENT,
/// TEXCOORD_n and COLOR_n accessor of every mesh primitive. A type that glTF does not allow
/// fails with "<file>: mesh M primitive P: NORMAL (accessor A) is byte, which glTF does not
/// allow; NORMAL may be ...". A type that only KHR_mesh_quantization allows, in a file that
/// does not declare the extension, is read as the extension defines, with one warning for the
/// whole file. Morph targets, which the extension widens further, are not checked here (they
/// are read as read_floats reads any accessor).
void check_attribute_types(const Context& ctx);

}  // namespace glint::gltf
