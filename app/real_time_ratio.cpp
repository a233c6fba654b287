#include "real_time_ratio.hpp"

#include <cmath>
#include <cstdio>

namespace rfem::app {

std::string realTimeRatio(double simulatedSeconds, double cpuSeconds) {
    if (!(simulatedSeconds > 0.0) || !(cpuSeconds > 0.0)) return "";
    const double speed = simulatedSeconds / cpuSeconds;
    if (std::abs(speed - 1.0) < 0.05) return "as fast as real time";
    const double factor = speed > 1.0 ? speed : 1.0 / speed;
    char text[64];
    std::snprintf(text, sizeof text, factor < 10.0 ? "%.2g× %s than real time" : "%.0f× %s than real time", factor,
                  speed > 1.0 ? "faster" : "slower");
    return text;
}

}  // namespace rfem::app
