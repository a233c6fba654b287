// Tip traces as CSV: `# ` comment lines (the provenance, provenance.hpp), the header
// `t,U2,U3,theta,U,kinetic,elastic`, one row per output sample.
#pragma once

#include <string>
#include <vector>

#include "rfem/studies/atomic_file.hpp"
#include "rfem/integrators.hpp"

namespace rfem::studies {

/// CSV text of a run. A run that did not reach its end time gets a final comment line
/// `# status: <status>: <message>` so that a reader sees the traces stop early and why.
/// `comments` ("# …\n" lines, csvComments(provenance)) go before the header.
std::string traceCsv(const RunResult& result, const std::string& comments = "");

/// The same text streamed to `path` as the samples come (RunControl::onSample), without
/// keeping them: add() each sample, then finish() with the result (its status line) to put the
/// file in place. Destroyed unfinished, it leaves no file. A write that fails (a full disk)
/// makes add() return false and finish() keep the complete rows written, then a status line
/// saying why they stop (if it fits); other failures throw std::runtime_error.
class TraceCsvWriter {
public:
    /// `comments` ("# …\n" lines, csvComments(provenance)) are written before the header.
    explicit TraceCsvWriter(const std::string& path, WriteCall writeCall = {}, const std::string& comments = "");
    /// False once a write has failed: the row is not written, nor any after it.
    bool add(const Sample& sample);
    void finish(const RunResult& result);
    /// Why writing stopped ("cannot write PATH: No space left on device"), or "".
    const std::string& writeError() const { return writeError_; }

private:
    AtomicFileWriter file_;
    std::string writeError_;
};

/// Reads such text back: one Sample (t, tip, energies) per row; `#` comment lines are
/// skipped. The header must start with t,U2,U3,theta,U. Throws std::runtime_error naming
/// `sourceName` and the line of the first malformed row.
std::vector<Sample> parseTraceCsv(const std::string& text, const std::string& sourceName);

}  // namespace rfem::studies
