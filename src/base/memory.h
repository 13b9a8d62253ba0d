#pragma once

#include <cstddef>

namespace glint {

/// Memory the system can still hand out (Linux MemAvailable, capped by a cgroup limit when one
/// is set), in bytes; 0 when unknown.
std::size_t available_memory();

/// The process's peak resident memory so far, in bytes.
std::size_t peak_memory();

}  // namespace glint
