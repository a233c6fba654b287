#include "rfem/studies/progress.hpp"

#include <cmath>
#include <cstdio>

namespace rfem::studies {

std::string progressLine(const BenchRecord& r, size_t done, size_t total) {
    char line[300];
    std::snprintf(line, sizeof line, "[%3zu/%zu] n = %-4d %-22s %-15s %-11s %8.3f s CPU", done, total, r.n,
                  r.family.c_str(), r.setting.c_str(), benchStatusName(r.status).c_str(),
                  std::isfinite(r.cpuSeconds) ? r.cpuSeconds : 0.0);
    return line;
}

}  // namespace rfem::studies
