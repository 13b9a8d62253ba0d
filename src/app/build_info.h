#pragma once

#include <string>

namespace glint {

/// The git commit the binary was built from (12 hex digits, "-modified" when src/ had
/// uncommitted changes), or "unknown" for a build outside a git checkout.
extern const char* const build_commit;

/// What `glint --version` prints: the version, then the commit, the instruction set of the BVH
/// node tests and the OpenImageIO library in use, one per line. A render farm compares these
/// across its nodes, because only the same build renders parts that merge bit for bit.
std::string version_text();

}  // namespace glint
