// How a run's CPU time compares with the time it simulated, in words for the run summary.
#pragma once

#include <string>

namespace rfem::app {

/// "3400× faster than real time", "7.2× slower than real time", "as fast as real time" (within
/// 5 %), or "" when either time is not positive. Two significant figures below 10, whole numbers
/// above.
std::string realTimeRatio(double simulatedSeconds, double cpuSeconds);

}  // namespace rfem::app
