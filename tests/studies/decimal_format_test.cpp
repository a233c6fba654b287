// The CSV's decimal formatting against printf itself, digit for digit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "rfem/studies/decimal_format.hpp"

namespace rfem::app {
namespace {

std::string viaPrintf(double x, int significant, bool general) {
    char buffer[64];
    if (general)
        std::snprintf(buffer, sizeof buffer, "%.*g", significant, x);
    else
        std::snprintf(buffer, sizeof buffer, "%.*e", significant - 1, x);
    return buffer;
}

std::string viaFormat(double x, int significant, bool general) {
    char buffer[64];
    char* end = general ? studies::formatGeneral(buffer, x, significant) : studies::formatScientific(buffer, x, significant);
    return std::string(buffer, end);
}

void expectSame(double x, int significant) {
    EXPECT_EQ(viaFormat(x, significant, false), viaPrintf(x, significant, false)) << "%e of " << x;
    EXPECT_EQ(viaFormat(x, significant, true), viaPrintf(x, significant, true)) << "%g of " << x;
}

TEST(DecimalFormat, MatchesPrintfOnRandomValuesOfEveryMagnitude) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
    std::uniform_int_distribution<int> exponent(-40, 40);
    for (int i = 0; i < 200000; ++i) {
        const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
        for (int significant : {10, 13, 17, 1, 5}) expectSame(x, significant);
        if (HasFailure()) return;
    }
}

TEST(DecimalFormat, MatchesPrintfOnRandomBitPatterns) {
    std::mt19937_64 rng(11);
    for (int i = 0; i < 200000; ++i) {
        const std::uint64_t bits = rng();
        double x;
        std::memcpy(&x, &bits, sizeof x);
        for (int significant : {10, 13}) expectSame(x, significant);
        if (HasFailure()) return;
    }
}

TEST(DecimalFormat, MatchesPrintfOnTiesCarriesAndSpecialValues) {
    const double inf = std::numeric_limits<double>::infinity();
    for (double x : {0.0, -0.0, 1.0, -1.0, 0.5, 0.125, 2.5, 1e-5, 1e-4, 9.9999999999995, 9.99999999999949,
                     0.29, 30.0, 0.01, 1e10, 123456789012.5, 1e22, 1e23, 5e-324, 2.2250738585072014e-308,
                     1.7976931348623157e308, inf, -inf, std::nan(""), 4.35e-4, 3.486100e-01})
        for (int significant : {1, 2, 10, 13, 17}) expectSame(x, significant);
    // exact ties in binary: k + 0.5 scaled to the last digit
    for (int k = 0; k < 2000; ++k) {
        expectSame((static_cast<double>(k) + 0.5) * 1e-3, 4);
        expectSame(1000000000000.5 + k, 13);
    }
    // the times of a run: k × 0.01
    for (int k = 0; k <= 100000; ++k) expectSame(static_cast<double>(k) * 0.01, 10);
}

}  // namespace
}  // namespace rfem::app
