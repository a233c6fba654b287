#include "rfem/machine_facts.hpp"

#include <sys/statvfs.h>
#include <unistd.h>

namespace rfem {
namespace {

// "dir/file.csv" → "dir", "file.csv" → ".", "/file.csv" → "/"
std::string directoryOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

class SystemFacts final : public MachineFacts {
public:
    std::optional<std::uint64_t> freeDiskBytes(const std::string& path) const override {
        struct statvfs fs {};
        if (::statvfs(directoryOf(path).c_str(), &fs) != 0) return std::nullopt;
        return static_cast<std::uint64_t>(fs.f_bavail) * static_cast<std::uint64_t>(fs.f_frsize);
    }
    std::optional<std::uint64_t> physicalMemoryBytes() const override {
        const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
        if (pages <= 0 || pageSize <= 0) return std::nullopt;
        return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
    }
};

}  // namespace

const MachineFacts& thisMachine() {
    static const SystemFacts facts;
    return facts;
}

}  // namespace rfem
