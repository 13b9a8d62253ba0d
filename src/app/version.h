#pragma once

namespace glint {

/// What `glint --version` prints and EXR parts record as glint:version.
inline constexpr const char* glint_version = "glint 0.1.0";

}  // namespace glint
