// The log axis of the bench charts: decades enclosing the data, strides on wide ranges, labels.
#include <gtest/gtest.h>

#include <cmath>

#include "plot/log_axis.hpp"

namespace rfem::plot {
namespace {

TEST(LogAxis, WidensToTheEnclosingDecades) {
    const LogAxis a = makeLogAxis(2e-7, 3e-3, 12);
    EXPECT_EQ(a.loExponent, -7);
    EXPECT_EQ(a.hiExponent, -2);
    EXPECT_EQ(a.tickStride, 1);
    EXPECT_EQ(a.tickExponents, (std::vector<int>{-7, -6, -5, -4, -3, -2}));
}

TEST(LogAxis, ExactDecadesStayOnTheirDecade) {
    // 1e-6 is not exactly representable: its log10 may fall a hair below -6
    const LogAxis a = makeLogAxis(1e-6, 1e-2, 12);
    EXPECT_EQ(a.loExponent, -6);
    EXPECT_EQ(a.hiExponent, -2);
}

TEST(LogAxis, ValuesInOneDecadeGetAWholeDecade) {
    const LogAxis a = makeLogAxis(0.3, 0.5, 8);
    EXPECT_EQ(a.loExponent, -1);
    EXPECT_EQ(a.hiExponent, 0);
    const LogAxis b = makeLogAxis(10.0, 10.0, 8);
    EXPECT_EQ(b.hiExponent - b.loExponent, 1);
}

TEST(LogAxis, WideRangesTickEveryFewDecadesOnMultiplesOfTheStride) {
    const LogAxis a = makeLogAxis(3e-13, 2e4, 6);  // 18 decades, at most ~6 ticks
    EXPECT_GT(a.tickStride, 1);
    EXPECT_LE(a.tickExponents.size(), 7u);
    EXPECT_LE(a.loExponent, -13);
    EXPECT_GE(a.hiExponent, 5);
    for (int e : a.tickExponents) EXPECT_EQ(e % a.tickStride, 0) << e;
    EXPECT_EQ(a.tickExponents.front(), a.loExponent);
    EXPECT_EQ(a.tickExponents.back(), a.hiExponent);
}

TEST(LogAxis, FractionIsLinearInTheLogarithm) {
    const LogAxis a = makeLogAxis(1e-4, 1e0, 10);
    EXPECT_NEAR(a.fraction(1e-4), 0.0, 1e-12);
    EXPECT_NEAR(a.fraction(1e-2), 0.5, 1e-12);
    EXPECT_NEAR(a.fraction(1.0), 1.0, 1e-12);
    EXPECT_GT(a.fraction(10.0), 1.0);
}

TEST(LogAxis, BadBoundsGiveADefaultAxis) {
    for (const LogAxis& a : {makeLogAxis(0.0, 1.0, 5), makeLogAxis(-1.0, 1.0, 5), makeLogAxis(NAN, 1.0, 5),
                             makeLogAxis(1.0, INFINITY, 5)}) {
        EXPECT_EQ(a.loExponent, -1);
        EXPECT_EQ(a.hiExponent, 0);
        EXPECT_FALSE(a.tickExponents.empty());
    }
}

TEST(LogAxis, SwappedBoundsAreSorted) {
    const LogAxis a = makeLogAxis(1e3, 1e-1, 10);
    EXPECT_EQ(a.loExponent, -1);
    EXPECT_EQ(a.hiExponent, 3);
}

TEST(LogAxis, DecadeLabelsAreShortAscii) {
    EXPECT_EQ(decadeLabel(-6), "1e-6");
    EXPECT_EQ(decadeLabel(0), "1");
    EXPECT_EQ(decadeLabel(1), "10");
    EXPECT_EQ(decadeLabel(3), "1e3");
}

}  // namespace
}  // namespace rfem::plot
