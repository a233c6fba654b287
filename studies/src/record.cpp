#include "rfem/studies/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rfem::studies {

std::string benchStatusName(BenchStatus s) {
    switch (s) {
        case BenchStatus::Ok: return "ok";
        case BenchStatus::Unstable: return "unstable";
        case BenchStatus::Failed: return "failed";
        case BenchStatus::Timeout: return "timeout";
        case BenchStatus::Unavailable: return "unavailable";
    }
    return "?";
}

namespace {

double maxOf(std::initializer_list<double> values) {
    double best = kNotMeasured;
    for (double v : values)
        if (std::isfinite(v) && !(v <= best)) best = v;
    return best;
}

std::string csvNumber(double v) {
    if (!std::isfinite(v)) return "";
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

std::string quoted(const std::string& text) {
    // '#' too: a reader skipping comments (pandas' comment='#') cuts a line at an unquoted one
    if (text.find_first_of(",\"\n\r#") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) {
        if (c == '"') out += '"';
        out += c == '\n' || c == '\r' ? ' ' : c;
    }
    return out + "\"";
}

}  // namespace

double BenchRecord::maxRelativeError() const {
    return maxOf({maxRelError[0], maxRelError[1], maxRelError[2], maxRelError[3]});
}

double BenchRecord::maxDisplacementError() const { return maxOf({maxAbsError[0], maxAbsError[1], maxAbsError[3]}); }

std::string benchCsvHeader() {
    return "method,family,n,setting,status,rel_err_max,rel_err_U2,rel_err_U3,rel_err_theta,rel_err_U,"
           "abs_err_U2_m,abs_err_U3_m,abs_err_theta_rad,abs_err_U_m,cpu_s,steps,rhs_evals,jacobian_evals,message";
}

std::string benchCsv(const std::vector<BenchRecord>& records, const std::string& comments) {
    std::string csv = comments + benchCsvHeader() + "\n";
    for (const BenchRecord& r : records) {
        csv += quoted(r.method) + "," + quoted(r.family) + "," + std::to_string(r.n) + "," + quoted(r.setting) + "," +
               benchStatusName(r.status) + "," + csvNumber(r.maxRelativeError());
        for (double e : r.maxRelError) csv += "," + csvNumber(e);
        for (double e : r.maxAbsError) csv += "," + csvNumber(e);
        csv += "," + csvNumber(r.cpuSeconds) + "," + std::to_string(r.steps) + "," + std::to_string(r.rhsEvaluations) +
               "," + std::to_string(r.jacobianEvaluations) + "," + quoted(r.message) + "\n";
    }
    return csv;
}

}  // namespace rfem::studies
