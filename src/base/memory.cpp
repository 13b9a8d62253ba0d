#include "base/memory.h"

#include <sys/resource.h>
#include <algorithm>
#include <fstream>
#include <string>

namespace glint {

std::size_t available_memory() {
    std::size_t available = 0;
    std::ifstream meminfo("/proc/meminfo");
    for (std::string key; meminfo >> key;) {
        std::size_t kib = 0;
        meminfo >> kib;
        if (key == "MemAvailable:") {
            available = kib * 1024;
            break;
        }
        meminfo.ignore(64, '\n');
    }
    // A container's limit can be far below what the host has free.
    std::ifstream limit_file("/sys/fs/cgroup/memory.max");
    std::string limit;
    if (limit_file >> limit && limit != "max") {
        std::size_t used = 0;
        std::ifstream("/sys/fs/cgroup/memory.current") >> used;
        const std::size_t cap = std::stoull(limit);
        const std::size_t room = cap > used ? cap - used : 0;
        available = available ? std::min(available, room) : room;
    }
    return available;
}

std::size_t peak_memory() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return std::size_t(usage.ru_maxrss) * 1024;  // ru_maxrss is in KiB on Linux.
}

}  // namespace glint
