#include "rfem/studies/trace_csv.hpp"

#include <cmath>
#include <cstring>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "rfem/studies/decimal_format.hpp"

namespace rfem::studies {

namespace {

constexpr const char* kHeader = "t,U2,U3,theta,U,kinetic,elastic\n";

// One row, as printf's "%.10g,%.12e,%.12e,%.12e,%.12e,%.9e,%.9e\n" by decimal_format.hpp
// (printf itself spent ~2 ms on the 3001 rows of a spin-up); returns its end. Under 200 chars.
char* formatRow(char* line, const Sample& s) {
    char* p = formatGeneral(line, s.t, 10);
    for (double v : {s.tip.U2, s.tip.U3, s.tip.theta, s.tip.U}) {
        *p++ = ',';
        p = formatScientific(p, v, 13);
    }
    for (double v : {s.energy.kinetic, s.energy.elastic}) {
        *p++ = ',';
        p = formatScientific(p, v, 10);
    }
    *p++ = '\n';
    return p;
}

std::string statusLine(const RunResult& result) {
    if (result.status == RunStatus::Ok) return "";
    std::string message = result.message;
    for (char& c : message)
        if (c == '\n') c = ' ';
    return "# status: " + statusName(result.status) + ": " + message + "\n";
}

}  // namespace

std::string traceCsv(const RunResult& result, const std::string& comments) {
    std::string out = comments + kHeader;
    out.reserve(out.size() + 140 * result.samples.size());
    char line[256];
    for (const Sample& s : result.samples) out.append(line, formatRow(line, s));
    return out + statusLine(result);
}

TraceCsvWriter::TraceCsvWriter(const std::string& path, WriteCall writeCall, const std::string& comments)
    : file_(path, std::move(writeCall)) {
    file_.write(comments);
    file_.write(kHeader, std::strlen(kHeader));
}

bool TraceCsvWriter::add(const Sample& sample) {
    if (!writeError_.empty()) return false;
    char line[256];
    try {
        file_.write(line, static_cast<std::size_t>(formatRow(line, sample) - line));
    } catch (const FileWriteError& e) {
        writeError_ = e.what();
        return false;
    }
    return true;
}

void TraceCsvWriter::finish(const RunResult& result) {
    if (writeError_.empty()) {
        try {
            file_.write(statusLine(result));
            file_.commit();
            return;
        } catch (const FileWriteError& e) {
            writeError_ = e.what();
        }
    }
    // the rows that reached the disk whole stay; the status line says why they stop
    RunResult stopped;
    stopped.status = RunStatus::Failed;
    stopped.message = writeError_ + "; the rows written whole before it are kept";
    file_.keepWholeLines(statusLine(stopped));
}

std::vector<Sample> parseTraceCsv(const std::string& text, const std::string& sourceName) {
    std::istringstream in(text);
    std::string line;
    int lineNumber = 0;
    bool headerSeen = false;
    std::vector<Sample> samples;
    const auto fail = [&](const std::string& why) {
        throw std::runtime_error(sourceName + ":" + std::to_string(lineNumber) + ": " + why);
    };
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        if (!headerSeen) {
            if (line.rfind("t,U2,U3,theta,U", 0) != 0) fail("not a trace CSV: the header must start with t,U2,U3,theta,U");
            headerSeen = true;
            continue;
        }
        std::vector<double> values;
        std::istringstream row(line);
        std::string cell;
        while (std::getline(row, cell, ',')) {
            size_t used = 0;
            double v = 0.0;
            try {
                v = std::stod(cell, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != cell.size()) fail("'" + cell + "' is not a number");
            values.push_back(v);
        }
        if (values.size() < 5) fail("a row needs at least t,U2,U3,theta,U");
        Sample s;
        s.t = values[0];
        s.tip = {values[1], values[2], values[3], values[4]};
        if (values.size() >= 7) s.energy = {values[5], values[6]};
        if (!std::isfinite(s.t) || (!samples.empty() && s.t <= samples.back().t)) fail("times must increase");
        samples.push_back(s);
    }
    if (!headerSeen) throw std::runtime_error(sourceName + ": empty, no trace CSV header");
    return samples;
}

}  // namespace rfem::studies
