#include "rfem/studies/report.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace rfem::studies {
namespace {

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* pattern, ...) {
    char text[512];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(text, sizeof text, pattern, args);
    va_end(args);
    return text;
}

}  // namespace

const BenchRecord* fastestToTarget(const std::vector<BenchRecord>& records, int n, double target) {
    const BenchRecord* best = nullptr;
    for (const BenchRecord& r : records)
        if (r.n == n && r.status == BenchStatus::Ok && r.maxDisplacementError() <= target &&
            (!best || r.cpuSeconds < best->cpuSeconds))
            best = &r;
    return best;
}

std::string summaryTable(const std::vector<BenchRecord>& records, const std::vector<int>& ns,
                         const std::vector<double>& floors) {
    std::string out = format("%-4s %-22s %-9s %-15s %9s %8s   %-22s %8s\n", "n", "family", "runs ok", "most accurate",
                             "rel err", "cpu [s]", "cheapest to 1e-5 m", "cpu [s]");
    bool anyAtFloor = false;
    std::string predicted;
    for (size_t k = 0; k < ns.size(); ++k) {
        const int n = ns[k];
        const double floor = k < floors.size() ? floors[k] : 0.0;
        std::vector<std::string> families;
        for (const BenchRecord& r : records)
            if (r.n == n && (families.empty() || families.back() != r.family)) families.push_back(r.family);
        for (const std::string& family : families) {
            int total = 0, ok = 0;
            const BenchRecord *accurate = nullptr, *cheapest = nullptr, *any = nullptr, *atFloor = nullptr;
            for (const BenchRecord& r : records) {
                if (r.n != n || r.family != family) continue;
                ++total, any = &r;
                if (r.unstableAsPredicted())
                    predicted += format("  n = %-4d %s %s: unstable, as predicted\n", n, family.c_str(), r.setting.c_str());
                if (r.status != BenchStatus::Ok) continue;
                ++ok;
                if (!accurate || r.maxRelativeError() < accurate->maxRelativeError()) accurate = &r;
                if (floor > 0.0 && r.maxRelativeError() < floor && (!atFloor || r.cpuSeconds < atFloor->cpuSeconds))
                    atFloor = &r;
                if (r.maxDisplacementError() <= kTargetDisplacementError && (!cheapest || r.cpuSeconds < cheapest->cpuSeconds))
                    cheapest = &r;
            }
            std::string line = format("%-4d %-22s %3d/%-5d ", n, family.c_str(), ok, total);
            if (atFloor) {
                // the reference cannot tell these runs' errors from its own: no accuracy to rank
                line += format("%-15s %9s %8.3f   ", atFloor->setting.c_str(), "at floor*", atFloor->cpuSeconds);
                anyAtFloor = true;
            } else if (accurate) {
                line += format("%-15s %9.2e %8.3f   ", accurate->setting.c_str(), accurate->maxRelativeError(),
                               accurate->cpuSeconds);
            } else {
                line += format("%-15s %9s %8s   ", any ? benchStatusName(any->status).c_str() : "-", "-", "-");
            }
            if (cheapest)
                line += format("%-22s %8.3f", cheapest->setting.c_str(), cheapest->cpuSeconds);
            else
                line += format("%-22s %8s", "-", "-");
            out += line + "\n";
        }
    }
    if (anyAtFloor)
        out += "* at the reference's floor: the error is below what the reference resolves (100x its own) and\n"
               "  is not measured; the setting shown is the family's cheapest run there\n";
    if (!predicted.empty()) out += "\nmeant to be unstable (rk4 above its stability limit):\n" + predicted;
    out += "\nfastest to a max tip displacement error <= 1e-5 m (U2, U3, U):\n";
    for (int n : ns) {
        const BenchRecord* best = fastestToTarget(records, n, kTargetDisplacementError);
        if (best)
            out += format("  n = %-4d %s, %s: %.3f s CPU (error %.2e m)\n", n, best->family.c_str(), best->setting.c_str(),
                          best->cpuSeconds, best->maxDisplacementError());
        else
            out += format("  n = %-4d none of the runs\n", n);
    }
    return out;
}

}  // namespace rfem::studies
