// A shared object that links the static solver library, as a Python module will: it loads a
// scene and integrates it. embed_check_test.cpp dlopens it, which checks that the libraries are
// position-independent and that their thread-local scratch pools (scratch_buffer.hpp) work in
// an object loaded after the program started.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <string>

#include "rfem/integrators.hpp"
#include "rfem/model.hpp"
#include "rfem/scene.hpp"

namespace {

void copyMessage(const std::string& message, char* out, std::size_t size) {
    if (out && size > 0) std::snprintf(out, size, "%s", message.c_str());
}

}  // namespace

/// Integrates the scene at `scenePath` up to `endTime` [s]; on success 0, with the peak |U2| [m]
/// and the number of samples; else 1 and the reason in `error` (no exception crosses the C
/// boundary). The one symbol the module exports (the libraries' are hidden: CMakeLists.txt).
extern "C" __attribute__((visibility("default"))) int rfem_embed_check_run(const char* scenePath, double endTime,
                                                                           double* peakU2, long* samples,
                                                                           char* error, std::size_t errorSize) {
    try {
        char end[32];
        std::snprintf(end, sizeof end, "%.17g", endTime);
        const rfem::Scene scene = rfem::loadScene(scenePath, {std::string("time.end=") + end});
        const rfem::Model model(scene.model);
        const rfem::RunResult result = rfem::integrate(model, scene.solver, scene.time);
        if (result.status != rfem::RunStatus::Ok) {
            copyMessage(rfem::statusName(result.status) + ": " + result.message, error, errorSize);
            return 1;
        }
        double peak = 0.0;
        for (const rfem::Sample& s : result.samples) peak = std::max(peak, std::abs(s.tip.U2));
        *peakU2 = peak;
        *samples = static_cast<long>(result.samples.size());
        return 0;
    } catch (const std::exception& e) {
        copyMessage(e.what(), error, errorSize);
        return 1;
    }
}
