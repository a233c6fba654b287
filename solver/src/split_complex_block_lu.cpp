#include "split_complex_block_lu.hpp"

#include <cmath>
#include <utility>

#include "packet_pair.hpp"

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
    SplitComplexBlock out;
    invert(M, out);
    return out;
}

void invert(const SplitComplexBlock& M, SplitComplexBlock& out) {
    // Gauss–Jordan in place (half the work of one on [M | I]): after step c, column c holds the
    // column of the inverse that [M | I] would have turned from a unit vector then, with the
    // same operations on the same numbers (its unit and zeros are written first), so the values
    // are those of the augmented form; the row swaps are undone on the columns at the end.
    // Real and imaginary parts apart, each row three packets updated whole; the unit and the
    // zeros go into their lanes by register moves (setLane), as in newton_system.cpp's inverse6:
    // stored one by one and read back at once with their packets, each load stalled.
    Pair re[6][3], im[6][3];
    for (int r = 0; r < 6; ++r)
        for (int k = 0; k < 3; ++k) {
            re[r][k] = gatherPair(&M.re(r, 2 * k), &M.re(r, 2 * k + 1));
            im[r][k] = gatherPair(&M.im(r, 2 * k), &M.im(r, 2 * k + 1));
        }
    auto lane = [](const Pair (&row)[3], int c) { return row[c / 2][c % 2]; };
    int swappedWith[6];
#pragma GCC unroll 6
    for (int c = 0; c < 6; ++c) {
        int pivot = c;
        double best = std::abs(lane(re[c], c)) + std::abs(lane(im[c], c));
        for (int r = c + 1; r < 6; ++r) {
            const double size = std::abs(lane(re[r], c)) + std::abs(lane(im[r], c));
            if (size > best) best = size, pivot = r;
        }
        swappedWith[c] = pivot;
        if (pivot != c)
            for (int k = 0; k < 3; ++k) std::swap(re[c][k], re[pivot][k]), std::swap(im[c][k], im[pivot][k]);
        // row c /= its pivot p: times conj(p)/|p|²; its column c becomes the inverse's unit 1/p
        const double pr = lane(re[c], c), pi = lane(im[c], c), norm2 = pr * pr + pi * pi;
        const Pair sr = Pair::Constant(pr / norm2), si = Pair::Constant(-pi / norm2);
        re[c][c / 2] = setLane(re[c][c / 2], c % 2, 1.0), im[c][c / 2] = setLane(im[c][c / 2], c % 2, 0.0);
        Pair pivotRe[3], pivotIm[3];
        for (int k = 0; k < 3; ++k) {
            const Pair a = re[c][k], b = im[c][k];
            re[c][k] = pivotRe[k] = a * sr - b * si;
            im[c][k] = pivotIm[k] = a * si + b * sr;
        }
#pragma GCC unroll 6
        for (int r = 0; r < 6; ++r) {
            if (r == c) continue;
            const Pair fr = Pair::Constant(lane(re[r], c)), fi = Pair::Constant(lane(im[r], c));
            re[r][c / 2] = setLane(re[r][c / 2], c % 2, 0.0), im[r][c / 2] = setLane(im[r][c / 2], c % 2, 0.0);
            for (int k = 0; k < 3; ++k) {
                re[r][k] -= fr * pivotRe[k] - fi * pivotIm[k];
                im[r][k] -= fr * pivotIm[k] + fi * pivotRe[k];
            }
        }
    }
    // the row swaps undone on the columns, last first: column j of the inverse is column[j]
    int column[6] = {0, 1, 2, 3, 4, 5};
    for (int c = 5; c >= 0; --c) std::swap(column[c], column[swappedWith[c]]);
    for (int j = 0; j < 6; ++j)
        for (int r = 0; r < 6; ++r) out.re(r, j) = lane(re[r], column[j]), out.im(r, j) = lane(im[r], column[j]);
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
    // without dampers no RFE's q̈ depends on another's q̇: D is zero off the diagonal, so S's
    // blocks there are a real A times −c2, and E = −c2 (A_l P⁻¹), E S_{i−1,i} = −c2 (E A_u) take two
    // real products each instead of four
    auto rateFree = [](const Eigen::Matrix<double, 12, 12>& b) { return b.block<6, 6>(6, 6).cwiseAbs().maxCoeff() == 0.0; };
    const double c2r = c2.real(), c2i = c2.imag();
    SplitComplexBlock diag, lower;
    Block6 positions, re, im;
    bool previousUpperFree = false;  // J.upper[i − 1]'s D is zero
    for (size_t i = 0; i < n; ++i) {
        s(J.diag[i], diag);
        diag.re.diagonal().array() += 1.0;
        const bool upperFree = rateFree(J.upper[i]);
        if (upperFree) {  // −c2 A: the values of −c1 D − c2 A (±0 − x = −x)
            const auto A = J.upper[i].block<6, 6>(6, 0);
            sUpper[i].re = -(c2r * A);
            sUpper[i].im = -(c2i * A);
        } else {
            s(J.upper[i], sUpper[i]);
        }
        if (i > 0 && previousUpperFree && rateFree(J.lower[i])) {
            const SplitComplexBlock& P = pivotInverses[i - 1];
            SplitComplexBlock& E = eliminator[i];
            positions = J.lower[i].block<6, 6>(6, 0);
            product<Into::assign>(positions, P.re, re);
            product<Into::assign>(positions, P.im, im);
            E.re = -(c2r * re - c2i * im);
            E.im = -(c2r * im + c2i * re);
            positions = J.upper[i - 1].block<6, 6>(6, 0);
            product<Into::assign>(E.re, positions, re);
            product<Into::assign>(E.im, positions, im);
            diag.re += c2r * re - c2i * im;
            diag.im += c2r * im + c2i * re;
        } else if (i > 0) {
            s(J.lower[i], lower);
            multiply(lower, pivotInverses[i - 1], eliminator[i]);
            subtractProduct(diag, eliminator[i], sUpper[i - 1]);
        }
        invert(diag, pivotInverses[i]);  // in place: a returned block was copied by two memcpy calls
        previousUpperFree = upperFree;
    }
}

}  // namespace rfem
