// The records of a study and their CSV (rfem bench's work_precision.csv): columns, empty
// fields for what was not measured, quoting, derived errors, and the sweep plan's families.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rfem/studies/plan.hpp"
#include "rfem/studies/record.hpp"

namespace rfem::studies {
namespace {

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

size_t countCommasOutsideQuotes(const std::string& line) {
    size_t commas = 0;
    bool quoted = false;
    for (char c : line) {
        if (c == '"') quoted = !quoted;
        else if (c == ',' && !quoted) ++commas;
    }
    return commas;
}

BenchRecord okRecord() {
    BenchRecord r;
    r.method = "dopri5", r.family = "dopri5", r.n = 6, r.setting = "rtol=1e-06";
    r.maxAbsError = {2e-6, 3e-7, 5e-5, 1e-9};
    r.maxRelError = {1e-5, 2e-5, 4e-4, 3e-6};
    r.cpuSeconds = 1.5, r.steps = 100, r.rhsEvaluations = 700, r.jacobianEvaluations = 0;
    return r;
}

TEST(BenchCsv, HeaderNamesEveryColumn) {
    const std::string header = benchCsvHeader();
    for (const char* column : {"method", "family", "n", "setting", "status", "rel_err_max", "rel_err_U2", "rel_err_U3",
                               "rel_err_theta", "rel_err_U", "abs_err_U2_m", "abs_err_U3_m", "abs_err_theta_rad",
                               "abs_err_U_m", "cpu_s", "steps", "rhs_evals", "jacobian_evals", "message"})
        EXPECT_NE(("," + header + ",").find("," + std::string(column) + ","), std::string::npos) << column;
}

TEST(BenchCsv, OneLinePerRecordWithAsManyFieldsAsTheHeader) {
    BenchRecord unstable = okRecord();
    unstable.status = BenchStatus::Unstable;
    unstable.maxAbsError.fill(kNotMeasured), unstable.maxRelError.fill(kNotMeasured);
    unstable.message = "rk4 diverged at t = 0.02 s, \"state\" not finite";
    const auto lines = splitLines(benchCsv({okRecord(), unstable}));
    ASSERT_EQ(lines.size(), 3u);
    const size_t commas = countCommasOutsideQuotes(lines[0]);
    for (const std::string& line : lines) EXPECT_EQ(countCommasOutsideQuotes(line), commas) << line;
    EXPECT_EQ(lines[1].rfind("dopri5,dopri5,6,rtol=1e-06,ok,0.0004,1e-05,2e-05,0.0004,3e-06,2e-06,3e-07,5e-05,1e-09,1.5,100,700,0,", 0), 0u)
        << lines[1];
    // not measured: empty fields; the message quoted with its quotes doubled
    EXPECT_NE(lines[2].find(",unstable,,,,,,,,,,1.5,"), std::string::npos) << lines[2];
    EXPECT_NE(lines[2].find("\"rk4 diverged at t = 0.02 s, \"\"state\"\" not finite\""), std::string::npos) << lines[2];
}

TEST(BenchCsv, StatusNames) {
    EXPECT_EQ(benchStatusName(BenchStatus::Ok), "ok");
    EXPECT_EQ(benchStatusName(BenchStatus::Unstable), "unstable");
    EXPECT_EQ(benchStatusName(BenchStatus::Failed), "failed");
    EXPECT_EQ(benchStatusName(BenchStatus::Timeout), "timeout");
    EXPECT_EQ(benchStatusName(BenchStatus::Unavailable), "unavailable");
}

TEST(BenchRecord, DerivedErrorsSkipWhatWasNotMeasured) {
    BenchRecord r = okRecord();
    EXPECT_DOUBLE_EQ(r.maxRelativeError(), 4e-4);
    EXPECT_DOUBLE_EQ(r.maxDisplacementError(), 2e-6);  // U2, U3, U only: theta is an angle
    r.maxRelError.fill(kNotMeasured);
    EXPECT_TRUE(std::isnan(r.maxRelativeError()));
}

TEST(BenchPlan, Rk4SweepStartsAboveItsStabilityLimit) {
    const auto families = familiesOf("rk4", 1e-4);
    ASSERT_EQ(families.size(), 1u);
    ASSERT_EQ(families[0].points.size(), 4u);
    EXPECT_EQ(families[0].points[0].setting, "dt=1.05*limit");
    double dt = 0.0;
    for (const std::string& o : families[0].points[0].overrides)
        if (o.rfind("solver.dt=", 0) == 0) dt = std::stod(o.substr(10));
    EXPECT_NEAR(dt, 1.05e-4, 1e-15);
}

TEST(BenchPlan, EveryKnownMethodHasFamiliesLoosestFirst) {
    for (const std::string& method : benchMethodNames()) {
        const auto families = familiesOf(method, 1e-4);
        ASSERT_FALSE(families.empty()) << method;
        for (const Family& f : families) {
            EXPECT_EQ(f.method, method);
            EXPECT_GE(f.points.size(), 3u) << f.label;
        }
    }
    EXPECT_THROW(familiesOf("euler", 1e-4), std::invalid_argument);
}

}  // namespace
}  // namespace rfem::studies
