// Axis ticks of the plot widget: nice steps, coverage, counts, labels.
#include <gtest/gtest.h>

#include <cmath>

#include "plot/nice_ticks.hpp"

namespace rfem::plot {
namespace {

bool isNiceStep(double step) {
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    for (double m : {1.0, 2.0, 2.5, 5.0})
        if (std::abs(mantissa - m) < 1e-9) return true;
    return false;
}

TEST(NiceTicks, ZeroToTenInSixTicks) {
    const Ticks t = niceTicks(0.0, 10.0, 6);
    EXPECT_DOUBLE_EQ(t.step, 2.0);
    ASSERT_EQ(t.values.size(), 6u);
    EXPECT_DOUBLE_EQ(t.values.front(), 0.0);
    EXPECT_DOUBLE_EQ(t.values.back(), 10.0);
}

TEST(NiceTicks, StaysInsideTheRangeAtMultiplesOfTheStep) {
    const Ticks t = niceTicks(-0.0371, 0.0852, 7);
    EXPECT_TRUE(isNiceStep(t.step)) << t.step;
    ASSERT_GE(t.values.size(), 2u);
    EXPECT_LE(t.values.size(), 7u);
    for (double v : t.values) {
        EXPECT_GE(v, -0.0371 - 1e-12);
        EXPECT_LE(v, 0.0852 + 1e-12);
        EXPECT_NEAR(v / t.step, std::round(v / t.step), 1e-9);
    }
    EXPECT_LE(t.values.front() - t.step, -0.0371);  // no tick left out at either end
    EXPECT_GE(t.values.back() + t.step, 0.0852);
}

TEST(NiceTicks, NeverMoreThanMaxCountOverManyRanges) {
    for (double lo : {-7.3, -1e-4, 0.0, 2.5, 1e3})
        for (double span : {1e-6, 0.37, 1.0, 9.99, 123.0, 3e5})
            for (int maxCount : {2, 3, 5, 8, 12}) {
                const Ticks t = niceTicks(lo, lo + span, maxCount);
                EXPECT_LE(static_cast<int>(t.values.size()), maxCount) << lo << " " << span << " " << maxCount;
                EXPECT_GE(t.values.size(), 1u);
                EXPECT_TRUE(isNiceStep(t.step));
            }
}

TEST(NiceTicks, ZeroIsExactlyZero) {
    const Ticks t = niceTicks(-0.3, 0.3, 7);
    bool hasZero = false;
    for (double v : t.values) hasZero |= (v == 0.0 && !std::signbit(v));
    EXPECT_TRUE(hasZero);
}

TEST(NiceTicks, DegenerateAndReversedAndNonFiniteRanges) {
    EXPECT_GE(niceTicks(2.0, 2.0, 5).values.size(), 2u);
    EXPECT_GE(niceTicks(0.0, 0.0, 5).values.size(), 2u);
    const Ticks reversed = niceTicks(10.0, 0.0, 6);
    EXPECT_DOUBLE_EQ(reversed.values.front(), 0.0);
    EXPECT_TRUE(niceTicks(NAN, 1.0, 5).values.empty());
    EXPECT_TRUE(niceTicks(0.0, INFINITY, 5).values.empty());
}

TEST(ExpandToNiceRange, EndsOnTicks) {
    double lo = -0.0371, hi = 0.0852;
    expandToNiceRange(lo, hi, 7);
    const Ticks t = niceTicks(lo, hi, 7);
    EXPECT_LE(lo, -0.0371);
    EXPECT_GE(hi, 0.0852);
    EXPECT_NEAR(t.values.front(), lo, 1e-12);
    EXPECT_NEAR(t.values.back(), hi, 1e-12);
}

TEST(TickLabel, DecimalsFollowTheStep) {
    EXPECT_EQ(tickLabel(2.0, 1.0), "2");
    EXPECT_EQ(tickLabel(0.5, 0.5), "0.5");
    EXPECT_EQ(tickLabel(0.25, 0.25), "0.25");
    EXPECT_EQ(tickLabel(-0.04, 0.02), "-0.04");
    EXPECT_EQ(tickLabel(1e-17, 0.1), "0");
    EXPECT_EQ(tickLabel(2.5e-4, 2.5e-5), "2.50e-04");
    EXPECT_EQ(tickLabel(7.5, 2.5), "7.5");
    EXPECT_EQ(tickLabel(2e-4, 1e-4), "2e-04");
}

}  // namespace
}  // namespace rfem::plot

namespace rfem::plot {
namespace {

// A tiny range across zero with a small tick budget keeps its scale (it used to blow up to
// [−50, 0] when only two ticks were allowed).
TEST(ExpandToNiceRange, SmallBudgetAcrossZeroKeepsTheScale) {
    for (int maxCount : {1, 2, 3, 5}) {
        double lo = -2.3e-4, hi = 4e-8;
        expandToNiceRange(lo, hi, maxCount);
        EXPECT_LE(lo, -2.3e-4) << maxCount;
        EXPECT_GE(hi, 4e-8) << maxCount;
        EXPECT_LT(hi - lo, 1e-2) << maxCount;
    }
}

}  // namespace
}  // namespace rfem::plot
