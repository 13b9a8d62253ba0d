#pragma once

// Internal to the glTF loader: the parsed model and where diagnostics go.

#include <tiny_gltf.h>
#include <cstdio>
#include <string>
#include <vector>

#include "base/error.h"

namespace glint::gltf {

/// A number as "%g" prints it, for messages: 0.5, -2, 1e+30.
inline std::string number(double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%g", v);
    return s;
}

/// "mesh M 'name'" (the name only when the file gives one), as messages name a mesh.
inline std::string mesh_name(const tinygltf::Model& model, int mesh) {
    const std::string& name = model.meshes[mesh].name;
    return "mesh " + std::to_string(mesh) + (name.empty() ? "" : " '" + name + "'");
}

/// The parsed document plus the file name and warning list every diagnostic needs.
struct Context {
    const tinygltf::Model& model;
    std::string file;
    std::vector<std::string>& warnings;

    /// Throws the one-line "<file>: <what>" error.
    [[noreturn]] void fail(const std::string& what) const { throw Error(file + ": " + what); }
    void warn(const std::string& what) const { warnings.push_back(file + ": " + what); }
};

}  // namespace glint::gltf
