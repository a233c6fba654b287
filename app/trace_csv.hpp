// Tip traces as CSV: header `t,U2,U3,theta,U,kinetic,elastic`, one row per output sample.
#pragma once

#include <string>
#include <vector>

#include "rfem/integrators.hpp"

namespace rfem::app {

/// CSV text of a run. A run that did not reach its end time gets a final comment line
/// `# status: <status>: <message>` so that a reader sees the traces stop early and why.
std::string traceCsv(const RunResult& result);

/// Reads such text back: one Sample (t, tip, energies) per row; `#` comment lines are
/// skipped. The header must start with t,U2,U3,theta,U. Throws std::runtime_error naming
/// `sourceName` and the line of the first malformed row.
std::vector<Sample> parseTraceCsv(const std::string& text, const std::string& sourceName);

}  // namespace rfem::app
