// What the machine offers a run: free disk space and physical memory. An interface, so that the
// pre-flight check (preflight.hpp) can be tested against a small disk or a small machine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace rfem {

class MachineFacts {
public:
    virtual ~MachineFacts() = default;
    /// Bytes an unprivileged writer may still put on the file system that holds `path` (a file
    /// that need not exist yet: its directory is asked). Empty when it cannot be told.
    virtual std::optional<std::uint64_t> freeDiskBytes(const std::string& path) const = 0;
    /// Bytes of physical memory of the machine. Empty when it cannot be told.
    virtual std::optional<std::uint64_t> physicalMemoryBytes() const = 0;
};

/// The machine this process runs on (statvfs, sysconf).
const MachineFacts& thisMachine();

}  // namespace rfem
