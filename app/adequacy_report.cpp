#include "adequacy_report.hpp"

#include <cstdio>

#include "rfem/adequacy.hpp"

namespace rfem::app {

int printAdequacyWarnings(const char* command, const Scene& scene, const Model& model, double peakRotationRad,
                          double omegaMax) {
    const std::vector<std::string> warnings =
        adequacyWarnings(scene, warningFigures(model, scene, omegaMax, true), peakRotationRad);
    for (const std::string& w : warnings) std::fprintf(stderr, "rfem %s: warning: %s\n", command, w.c_str());
    return static_cast<int>(warnings.size());
}

}  // namespace rfem::app
