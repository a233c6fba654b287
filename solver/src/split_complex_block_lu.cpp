#include "split_complex_block_lu.hpp"

#include <cmath>

namespace rfem {
namespace {

using Block6 = Eigen::Matrix<double, 6, 6>;

// out (op)= a b for 6×6 blocks, column by column: each b(k, j) broadcast once for the three
// packets of a's column k (Eigen's lazy product broadcasts it for each packet: ~15 % more
// instructions); the same sums in the same order, so the same numbers
enum class Into { assign, add, subtract };
template <Into op>
void product(const Block6& a, const Block6& b, Block6& out) {
    for (int j = 0; j < 6; ++j) {
        Eigen::Matrix<double, 6, 1> sum = a.col(0) * b(0, j);
        for (int k = 1; k < 6; ++k) sum += a.col(k) * b(k, j);
        if constexpr (op == Into::assign) out.col(j) = sum;
        if constexpr (op == Into::add) out.col(j) += sum;
        if constexpr (op == Into::subtract) out.col(j) -= sum;
    }
}

// (a + ib)(c + id) into out (out must not alias the factors)
void multiply(const SplitComplexBlock& x, const SplitComplexBlock& y, SplitComplexBlock& out) {
    product<Into::assign>(x.re, y.re, out.re);
    product<Into::subtract>(x.im, y.im, out.re);
    product<Into::assign>(x.re, y.im, out.im);
    product<Into::add>(x.im, y.re, out.im);
}

// x −= y z
void subtractProduct(SplitComplexBlock& x, const SplitComplexBlock& y, const SplitComplexBlock& z) {
    product<Into::subtract>(y.re, z.re, x.re);
    product<Into::add>(y.im, z.im, x.re);
    product<Into::subtract>(y.re, z.im, x.im);
    product<Into::subtract>(y.im, z.re, x.im);
}

}  // namespace

SplitComplexBlock inverse(const SplitComplexBlock& M) {
    // Gauss–Jordan in place (half the work of one on [M | I]): after step c, column c holds the
    // column of the inverse that [M | I] would have turned from a unit vector then, with the
    // same operations on the same numbers (its unit and zeros are written first), so the values
    // are those of the augmented form; the row swaps are undone on the columns at the end.
    // Real and imaginary parts apart, in row-major blocks whose rows are updated as vectors
    // (plain loops on double[6][6] stayed scalar: twice the instructions, the same values).
    using Rows = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
    using Row = Eigen::Matrix<double, 1, 6>;
    Rows re = M.re, im = M.im;
    int swappedWith[6];
    for (int c = 0; c < 6; ++c) {
        int pivot = c;
        double best = std::abs(re(c, c)) + std::abs(im(c, c));
        for (int r = c + 1; r < 6; ++r) {
            const double size = std::abs(re(r, c)) + std::abs(im(r, c));
            if (size > best) best = size, pivot = r;
        }
        swappedWith[c] = pivot;
        if (pivot != c) re.row(c).swap(re.row(pivot)), im.row(c).swap(im.row(pivot));
        // row c /= its pivot p: times conj(p)/|p|²; its column c becomes the inverse's unit 1/p
        const double pr = re(c, c), pi = im(c, c), norm2 = pr * pr + pi * pi;
        const double sr = pr / norm2, si = -pi / norm2;
        re(c, c) = 1.0, im(c, c) = 0.0;
        const Row a = re.row(c), b = im.row(c);
        re.row(c) = a * sr - b * si;
        im.row(c) = a * si + b * sr;
        const Row pivotRe = re.row(c), pivotIm = im.row(c);
        for (int r = 0; r < 6; ++r) {
            if (r == c) continue;
            const double fr = re(r, c), fi = im(r, c);
            re(r, c) = 0.0, im(r, c) = 0.0;  // the unit vector's zero there
            re.row(r) -= fr * pivotRe - fi * pivotIm;
            im.row(r) -= fr * pivotIm + fi * pivotRe;
        }
    }
    for (int c = 5; c >= 0; --c)
        if (swappedWith[c] != c) re.col(c).swap(re.col(swappedWith[c])), im.col(c).swap(im.col(swappedWith[c]));
    return {re, im};
}

void SplitComplexBlockLu::factor(const BlockJacobian& J, std::complex<double> c1, std::complex<double> c2) {
    const size_t n = J.diag.size();
    sUpper.resize(n), eliminator.resize(n), pivotInverses.resize(n);
    // a block of S off the diagonal, −c1 D − c2 A
    auto s = [&](const Eigen::Matrix<double, 12, 12>& b, SplitComplexBlock& out) {
        const auto D = b.block<6, 6>(6, 6), A = b.block<6, 6>(6, 0);
        out.re = -c1.real() * D - c2.real() * A;
        out.im = -c1.imag() * D - c2.imag() * A;
    };
    SplitComplexBlock diag, lower;
    for (size_t i = 0; i < n; ++i) {
        s(J.diag[i], diag);
        diag.re.diagonal().array() += 1.0;
        s(J.upper[i], sUpper[i]);
        if (i > 0) {
            s(J.lower[i], lower);
            multiply(lower, pivotInverses[i - 1], eliminator[i]);
            subtractProduct(diag, eliminator[i], sUpper[i - 1]);
        }
        pivotInverses[i] = inverse(diag);
    }
}

}  // namespace rfem
