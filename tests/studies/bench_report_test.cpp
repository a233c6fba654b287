// The text summary of rfem bench (studies/report.hpp): a family whose best run is below the
// reference's floor is "at floor", not "most accurate" with an unresolved error; a run meant to
// be unstable that was is listed as unstable as predicted; the bench CSV takes its provenance
// comments before the header and quotes a '#' in a field (pandas' comment='#' would cut it).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rfem/studies/plan.hpp"
#include "rfem/studies/record.hpp"
#include "rfem/studies/report.hpp"

namespace rfem::studies {
namespace {

BenchRecord record(const std::string& family, const std::string& setting, double relError, double cpu) {
    BenchRecord r;
    r.method = family, r.family = family, r.n = 6, r.setting = setting;
    r.maxRelError = {relError, relError / 2, relError / 3, relError / 4};
    r.maxAbsError = {relError, relError, relError, relError};
    r.cpuSeconds = cpu;
    return r;
}

std::string lineOf(const std::string& text, const std::string& start) {
    const size_t at = text.find(start);
    if (at == std::string::npos) return "";
    return text.substr(at, text.find('\n', at) - at);
}

TEST(BenchReport, UnresolvedRunsAreAtTheFloorNotMostAccurate) {
    const std::vector<BenchRecord> records = {
        record("gauss6", "dt=0.1", 4e-6, 0.004), record("gauss6", "dt=0.05", 3e-9, 0.006),
        record("gauss6", "dt=0.01", 2e-12, 0.02),  // below the floor: its error is the reference's
        record("newmark", "dt=0.001", 2e-6, 0.03), record("newmark", "dt=0.0003", 2e-7, 0.1)};
    const double floor = 1e-8;
    const std::string withFloor = summaryTable(records, {6}, {floor});
    const std::string gauss = lineOf(withFloor, "6    gauss6");
    EXPECT_NE(gauss.find("at floor*"), std::string::npos) << withFloor;
    EXPECT_NE(gauss.find("dt=0.05"), std::string::npos) << gauss;  // the cheapest of those at the floor
    EXPECT_EQ(gauss.find("2.00e-12"), std::string::npos) << gauss;  // no unresolved error as a result
    EXPECT_NE(withFloor.find("* at the reference's floor"), std::string::npos) << withFloor;
    // a family above the floor keeps its most accurate run and error
    EXPECT_NE(lineOf(withFloor, "6    newmark").find("dt=0.0003        2.00e-07"), std::string::npos) << withFloor;
    // without a floor, as before: the smallest error
    EXPECT_NE(lineOf(summaryTable(records, {6}), "6    gauss6").find("2.00e-12"), std::string::npos);
}

TEST(BenchReport, PredictedInstabilityIsNotAFailure) {
    // the rk4 sweep marks its over-limit point, and only it
    const std::vector<Family> rk4 = familiesOf("rk4", 1e-3);
    ASSERT_EQ(rk4.size(), 1u);
    ASSERT_EQ(rk4[0].points.size(), 4u);
    EXPECT_EQ(rk4[0].points[0].setting, "dt=1.05*limit");
    EXPECT_TRUE(rk4[0].points[0].predictedUnstable);
    for (size_t k = 1; k < 4; ++k) EXPECT_FALSE(rk4[0].points[k].predictedUnstable) << rk4[0].points[k].setting;

    BenchRecord over = record("rk4", "dt=1.05*limit", NAN, 0.01);
    over.status = BenchStatus::Unstable, over.predictedUnstable = true;
    BenchRecord within = record("rk4", "dt=0.95*limit", 1e-7, 0.011);
    const std::string text = summaryTable({over, within}, {6}, {1e-9});
    EXPECT_NE(text.find("n = 6    rk4 dt=1.05*limit: unstable, as predicted"), std::string::npos) << text;
    // a run not meant to be unstable is not listed so
    over.predictedUnstable = false;
    EXPECT_EQ(summaryTable({over, within}, {6}, {1e-9}).find("as predicted"), std::string::npos);
    EXPECT_FALSE(over.unstableAsPredicted());
}

TEST(BenchReport, CsvTakesCommentsAndQuotesHashes) {
    BenchRecord r = record("rk4", "dt=1.05*limit", 1e-3, 0.01);
    r.message = "step #3 diverged";
    const std::string csv = benchCsv({r}, "# rfem 0.1.0\n# overrides: none\n");
    EXPECT_EQ(csv.rfind("# rfem 0.1.0\n# overrides: none\n" + benchCsvHeader() + "\n", 0), 0u) << csv;
    EXPECT_NE(csv.find(",\"step #3 diverged\"\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace rfem::studies
