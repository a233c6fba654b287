// The digits come from one multiplication y = a × 10^k, |x| = a: rounding y to an integer gives
// the correctly rounded decimal digits unless y is near a half-integer, within its rounding
// error; then y is formed again in double-double arithmetic (10^k held exactly as hi + lo for
// 0 ≤ k ≤ 27: 10^k = 5^k 2^k and 5^k < 2^63), with an error below 2⁻¹⁰⁰ relative, which decides
// unless y is within 1e-6 of the half-integer. That case, and every
// magnitude out of reach (|x| below ~1e-15 or at least 10^significant), go to std::to_chars,
// which is exact. Either way the result is printf's.
#include "rfem/studies/decimal_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace rfem::studies {
namespace {

constexpr int kMaxExactPower = 27;

struct DoubleDouble {
    double hi = 0.0, lo = 0.0;
};

// 10^k = hi + lo exactly, k = 0..27
const DoubleDouble* powersOfTen() {
    static const auto table = [] {
        struct Table {
            DoubleDouble p[kMaxExactPower + 1];
        } t{};
        std::uint64_t five = 1;  // 5^k
        for (int k = 0; k <= kMaxExactPower; ++k, five *= 5) {
            const double hi = static_cast<double>(five);  // rounded to 53 bits
            // five − hi is exact in signed 64 bits and has at most 11 significant bits
            const double lo = static_cast<double>(static_cast<std::int64_t>(five - static_cast<std::uint64_t>(hi)));
            t.p[k] = {std::ldexp(hi, k), std::ldexp(lo, k)};
        }
        return t;
    }();
    return table.p;
}

// a × b = p + e exactly (Dekker's product; no fused multiply-add needed)
void exactProduct(double a, double b, double& p, double& e) {
    constexpr double kSplit = 134217729.0;  // 2^27 + 1
    const double ca = kSplit * a, ah = ca - (ca - a), al = a - ah;
    const double cb = kSplit * b, bh = cb - (cb - b), bl = b - bh;
    p = a * b;
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
}

// The correctly rounded `significant` digits of a > 0 (finite) as an integer in
// [10^(s−1), 10^s) and the decimal exponent X with a ≈ digits × 10^(X − s + 1); false if the
// fast path cannot decide.
bool decimalDigits(double a, int significant, std::uint64_t& digits, int& exponent) {
    std::uint64_t bits;
    std::memcpy(&bits, &a, sizeof bits);
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    if (biased == 0) return false;  // subnormal
    // a in [2^(e2−1), 2^e2): its decimal exponent is about (e2 − 1) log10 2 (315653/2^20 is log10 2
    // to 1e-7); the loop corrects it by one either way
    const int e2 = biased - 1022;
    int E = ((e2 - 1) * 315653) >> 20;
    const DoubleDouble* p = powersOfTen();
    const double low = p[significant - 1].hi, high = p[significant].hi;  // exact for significant ≤ 17
    for (int attempt = 0; attempt < 3; ++attempt) {
        const int k = significant - 1 - E;
        if (k < 0 || k > kMaxExactPower) return false;
        double y = a * p[k].hi, error = 0.0;
        if (y >= high) {
            ++E;
            continue;
        }
        if (y < low) {
            --E;
            continue;
        }
        const double whole = static_cast<double>(static_cast<std::int64_t>(y));  // y < 2^57: exact
        double fraction = y - whole;
        // y carries a rounding error below 2⁻⁵² y (and 10^k's below 2⁻⁵³ for k > 22): far from a
        // tie that decides nothing; near one the exact product does
        if (std::fabs(fraction - 0.5) < 4e-16 * y + 1e-9) {
            exactProduct(a, p[k].hi, y, error);
            error += a * p[k].lo;  // y + error = a 10^k to ~2⁻¹⁰⁰ relative
            fraction = (y - whole) + error;
            if (std::fabs(fraction - 0.5) < 1e-6 || fraction < 0.0 || fraction >= 1.0) return false;
        }
        digits = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
        exponent = E;
        if (static_cast<double>(digits) == high) digits = static_cast<std::uint64_t>(low), ++exponent;  // 9.9…95 → 10.0…
        return static_cast<double>(digits) >= low;
    }
    return false;
}

// `count` decimal digits of value (< 10^count): eight at a time in 32-bit arithmetic, two per
// table look-up
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

void writeEight(char* out, std::uint32_t v) {  // v < 10^8
    const std::uint32_t high = v / 10000, low = v % 10000;
    std::memcpy(out, kPairs + 2 * (high / 100), 2);
    std::memcpy(out + 2, kPairs + 2 * (high % 100), 2);
    std::memcpy(out + 4, kPairs + 2 * (low / 100), 2);
    std::memcpy(out + 6, kPairs + 2 * (low % 100), 2);
}

char* writeDigits(char* out, std::uint64_t value, int count) {
    int i = count;
    while (i >= 8) {
        i -= 8;
        writeEight(out + i, static_cast<std::uint32_t>(value % 100000000));
        value /= 100000000;
    }
    auto small = static_cast<std::uint32_t>(value);
    while (i >= 2) {
        i -= 2;
        std::memcpy(out + i, kPairs + 2 * (small % 100), 2);
        small /= 100;
    }
    if (i == 1) out[0] = static_cast<char>('0' + small);
    return out + count;
}

char* writeExponent(char* out, int exponent) {
    *out++ = 'e';
    *out++ = exponent < 0 ? '-' : '+';
    const int e = exponent < 0 ? -exponent : exponent;
    return writeDigits(out, static_cast<std::uint64_t>(e), e >= 100 ? 3 : 2);
}

char* fallback(char* out, double x, std::chars_format format, int precision) {
    return std::to_chars(out, out + 32, x, format, precision).ptr;
}

}  // namespace

char* formatScientific(char* out, double x, int significant) {
    if (!std::isfinite(x)) return fallback(out, x, std::chars_format::scientific, significant - 1);
    char* p = out;
    if (std::signbit(x)) *p++ = '-';
    const double a = std::fabs(x);
    std::uint64_t digits = 0;
    int exponent = 0;
    if (a != 0.0 && !decimalDigits(a, significant, digits, exponent))  // zero: digits and exponent 0
        return fallback(out, x, std::chars_format::scientific, significant - 1);
    // the digits go one place right, then the first moves back before the point
    writeDigits(p + 1, digits, significant);
    p[0] = p[1];
    if (significant > 1) {
        p[1] = '.';
        p += significant + 1;
    } else {
        p += 1;
    }
    return writeExponent(p, exponent);
}

char* formatGeneral(char* out, double x, int significant) {
    if (!std::isfinite(x)) return fallback(out, x, std::chars_format::general, significant);
    char* p = out;
    if (std::signbit(x)) *p++ = '-';
    const double a = std::fabs(x);
    std::uint64_t digits = 0;
    int exponent = 0;
    if (a == 0.0) {
        *p++ = '0';
        return p;
    }
    if (!decimalDigits(a, significant, digits, exponent)) return fallback(out, x, std::chars_format::general, significant);
    char buffer[20] = {};
    writeDigits(buffer, digits, significant);
    int used = significant;  // without trailing zeros
    while (used > 1 && buffer[used - 1] == '0') --used;
    if (exponent < -4 || exponent >= significant) {  // the %e style
        *p++ = buffer[0];
        if (used > 1) {
            *p++ = '.';
            for (int i = 1; i < used; ++i) *p++ = buffer[i];
        }
        return writeExponent(p, exponent);
    }
    if (exponent < 0) {  // 0.000ddd
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -exponent - 1; ++i) *p++ = '0';
        for (int i = 0; i < used; ++i) *p++ = buffer[i];
        return p;
    }
    for (int i = 0; i <= exponent; ++i) *p++ = buffer[i];  // ddd.ddd
    if (used > exponent + 1) {
        *p++ = '.';
        for (int i = exponent + 1; i < used; ++i) *p++ = buffer[i];
    }
    return p;
}

}  // namespace rfem::studies
