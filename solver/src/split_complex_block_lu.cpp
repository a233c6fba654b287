#include "split_complex_block_lu.hpp"

#include <cmath>

namespace rfem {
namespace {

using Block6 = Eigen::Matrix<double, 6, 6>;

// (a + ib)(c + id) into out (out must not alias the factors)
void multiply(const SplitComplexBlock& x, const SplitComplexBlock& y, SplitComplexBlock& out) {
    out.re.noalias() = x.re * y.re;
    out.re.noalias() -= x.im * y.im;
    out.im.noalias() = x.re * y.im;
    out.im.noalias() += x.im * y.re;
}

// x −= y z
void subtractProduct(SplitComplexBlock& x, const SplitComplexBlock& y, const SplitComplexBlock& z) {
    x.re.noalias() -= y.re * z.re;
    x.re.noalias() += y.im * z.im;
    x.im.noalias() -= y.re * z.im;
    x.im.noalias() -= y.im * z.re;
}

}  // namespace

SplitComplexBlock inverse(const SplitComplexBlock& M) {
    // Gauss–Jordan in place (half the work of one on [M | I]): after step c, column c holds the
    // column of the inverse that [M | I] would have turned from a unit vector then, with the
    // same operations on the same numbers (its unit and zeros are written first), so the values
    // are those of the augmented form; the row swaps are undone on the columns at the end.
    // Real and imaginary parts apart, rows contiguous for the row operations.
    double re[6][6], im[6][6];
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) re[r][c] = M.re(r, c), im[r][c] = M.im(r, c);
    int swappedWith[6];
    for (int c = 0; c < 6; ++c) {
        int pivot = c;
        double best = std::abs(re[c][c]) + std::abs(im[c][c]);
        for (int r = c + 1; r < 6; ++r) {
            const double size = std::abs(re[r][c]) + std::abs(im[r][c]);
            if (size > best) best = size, pivot = r;
        }
        swappedWith[c] = pivot;
        if (pivot != c)
            for (int j = 0; j < 6; ++j) std::swap(re[c][j], re[pivot][j]), std::swap(im[c][j], im[pivot][j]);
        // row c /= its pivot p: times conj(p)/|p|²; its column c becomes the inverse's unit 1/p
        const double pr = re[c][c], pi = im[c][c], norm2 = pr * pr + pi * pi;
        const double sr = pr / norm2, si = -pi / norm2;
        re[c][c] = 1.0, im[c][c] = 0.0;
        for (int j = 0; j < 6; ++j) {
            const double a = re[c][j], b = im[c][j];
            re[c][j] = a * sr - b * si;
            im[c][j] = a * si + b * sr;
        }
        for (int r = 0; r < 6; ++r) {
            if (r == c) continue;
            const double fr = re[r][c], fi = im[r][c];
            re[r][c] = 0.0, im[r][c] = 0.0;  // the unit vector's zero there
            for (int j = 0; j < 6; ++j) {
                const double a = re[c][j], b = im[c][j];
                re[r][j] -= fr * a - fi * b;
                im[r][j] -= fr * b + fi * a;
            }
        }
    }
    for (int c = 5; c >= 0; --c)
        if (swappedWith[c] != c)
            for (int r = 0; r < 6; ++r) std::swap(re[r][c], re[r][swappedWith[c]]), std::swap(im[r][c], im[r][swappedWith[c]]);
    SplitComplexBlock X;
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) X.re(r, c) = re[r][c], X.im(r, c) = im[r][c];
    return X;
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
