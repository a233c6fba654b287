#include "rfem/studies/sweep_csv.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rfem/studies/decimal_format.hpp"

namespace rfem::studies {
namespace {

std::string scientific(double x) {
    if (!std::isfinite(x)) return "";
    char text[32];
    return std::string(text, formatScientific(text, x, 10));
}

// The value of metric `name` of a point (an ok one, or steps and CPU of any).
std::string metricField(const std::string& name, const SweepPointResult& r) {
    if (name == "steps") return std::to_string(r.steps);
    if (name == "cpu_s") return scientific(r.cpuSeconds);
    if (r.status != "ok") return "";
    const SweepMetrics& m = r.metrics;
    static const char* traces[] = {"U2", "U3", "theta", "U"};
    static const char* units[] = {"m", "m", "rad", "m"};
    for (int k = 0; k < 4; ++k) {
        const std::string t = traces[k], u = units[k];
        if (name == "peak_" + t + "_" + u) return scientific(m.peak[k]);
        if (name == "t_peak_" + t + "_s") return scientific(m.peakTime[k]);
        if (name == "residual_" + t + "_" + u) return scientific(m.residual[k]);
    }
    if (name == "t_rest_s") return scientific(m.restTime);
    if (name == "kinetic_end_J") return scientific(m.kineticEnd);
    if (name == "elastic_end_J") return scientific(m.elasticEnd);
    return "";
}

}  // namespace

const std::vector<std::string>& sweepMetricNames() {
    static const std::vector<std::string> names{
        "peak_U2_m",     "t_peak_U2_s",   "peak_U3_m",          "t_peak_U3_s",  "peak_theta_rad",
        "t_peak_theta_s", "peak_U_m",     "t_peak_U_s",         "t_rest_s",     "residual_U2_m",
        "residual_U3_m", "residual_theta_rad", "residual_U_m",  "kinetic_end_J", "elastic_end_J",
        "steps",         "cpu_s"};
    return names;
}

std::vector<std::string> parseMetricList(const std::string& list) {
    if (list.empty() || list == "all") return sweepMetricNames();
    std::vector<std::string> chosen;
    std::stringstream in(list);
    std::string name;
    while (std::getline(in, name, ',')) {
        bool known = false;
        for (const std::string& m : sweepMetricNames()) known |= m == name;
        if (!known) {
            std::string valid;
            for (const std::string& m : sweepMetricNames()) valid += (valid.empty() ? "" : ", ") + m;
            throw std::invalid_argument("--metrics: unknown metric '" + name + "' (valid: all, or some of " + valid + ")");
        }
        chosen.push_back(name);
    }
    if (chosen.empty()) throw std::invalid_argument("--metrics: give metric names, comma separated, or all");
    return chosen;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string q = "\"";
    for (const char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
    return q + "\"";
}

std::vector<std::string> csvFields(const std::string& line) {
    std::vector<std::string> fields(1);
    bool inQuotes = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == '"' && inQuotes && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
        else if (c == '"') inQuotes = !inQuotes;
        else if (c == ',' && !inQuotes) fields.emplace_back();
        else fields.back() += c;
    }
    return fields;
}

std::string sweepCsvHeader(const std::vector<std::string>& keys, const std::vector<std::string>& metrics) {
    std::string h;
    for (const std::string& k : keys) h += csvField(k) + ",";
    h += "status";
    for (const std::string& m : metrics) h += "," + m;
    return h + ",message";
}

std::string sweepCsvLine(const std::vector<std::string>& values, const SweepPointResult& result,
                         const std::vector<std::string>& metrics) {
    std::string line;
    for (const std::string& v : values) line += csvField(v) + ",";
    line += result.status;
    for (const std::string& m : metrics) line += "," + metricField(m, result);
    return line + "," + csvField(result.message);
}

int CsvTable::column(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k)
        if (header[k] == name) return static_cast<int>(k);
    return -1;
}

CsvTable parseCsvTable(const std::string& text) {
    CsvTable table;
    std::istringstream in(text);
    std::string line;
    bool haveHeader = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (!line.empty() && line.front() == '#') {
            table.comments.push_back(line);
            continue;
        }
        if (line.empty()) continue;
        if (!haveHeader) table.header = csvFields(line), haveHeader = true;
        else table.rows.push_back(csvFields(line));
    }
    return table;
}

}  // namespace rfem::studies
