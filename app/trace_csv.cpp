#include "trace_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace rfem::app {

std::string traceCsv(const RunResult& result) {
    std::string out = "t,U2,U3,theta,U,kinetic,elastic\n";
    // as printf's "%.10g,%.12e,%.12e,%.12e,%.12e,%.9e,%.9e\n", by std::to_chars: printf spent
    // ~2 ms on the 3001 rows of a spin-up, a fifth of the whole run
    out.reserve(out.size() + 140 * result.samples.size());
    char line[256];
    for (const Sample& s : result.samples) {
        char* p = line;
        auto put = [&](double value, std::chars_format format, int precision, char separator) {
            p = std::to_chars(p, line + sizeof line, value, format, precision).ptr;
            *p++ = separator;
        };
        put(s.t, std::chars_format::general, 10, ',');
        put(s.tip.U2, std::chars_format::scientific, 12, ',');
        put(s.tip.U3, std::chars_format::scientific, 12, ',');
        put(s.tip.theta, std::chars_format::scientific, 12, ',');
        put(s.tip.U, std::chars_format::scientific, 12, ',');
        put(s.energy.kinetic, std::chars_format::scientific, 9, ',');
        put(s.energy.elastic, std::chars_format::scientific, 9, '\n');
        out.append(line, p);
    }
    if (result.status != RunStatus::Ok) {
        std::string message = result.message;
        for (char& c : message)
            if (c == '\n') c = ' ';
        out += "# status: " + statusName(result.status) + ": " + message + "\n";
    }
    return out;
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

}  // namespace rfem::app
