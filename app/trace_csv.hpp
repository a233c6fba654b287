// Tip traces as CSV: header `t,U2,U3,theta,U,kinetic,elastic`, one row per output sample.
#pragma once

#include <string>

#include "rfem/integrators.hpp"

namespace rfem::app {

/// CSV text of a run. A run that did not reach its end time gets a final comment line
/// `# status: <status>: <message>` so that a reader sees the traces stop early and why.
std::string traceCsv(const RunResult& result);

}  // namespace rfem::app
