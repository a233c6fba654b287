#include "trace_csv.hpp"

#include <cstdio>

namespace rfem::app {

std::string traceCsv(const RunResult& result) {
    std::string out = "t,U2,U3,theta,U,kinetic,elastic\n";
    char line[256];
    for (const Sample& s : result.samples) {
        std::snprintf(line, sizeof line, "%.10g,%.12e,%.12e,%.12e,%.12e,%.9e,%.9e\n", s.t, s.tip.U2, s.tip.U3,
                      s.tip.theta, s.tip.U, s.energy.kinetic, s.energy.elastic);
        out += line;
    }
    if (result.status != RunStatus::Ok) {
        std::string message = result.message;
        for (char& c : message)
            if (c == '\n') c = ' ';
        out += "# status: " + statusName(result.status) + ": " + message + "\n";
    }
    return out;
}

}  // namespace rfem::app
