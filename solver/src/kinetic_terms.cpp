// Kinetic terms of one RFE by the closed forms (20)–(22) of the paper, which avoid the traces
// tr(S_pq U), 2 tr(S_pq V), tr(S_pq W), tr(S_p0 W) (docs/model.md §4; tests check the equality).
#include "rfem/model.hpp"

namespace rfem {

Eigen::Matrix<double, 6, 1> massDiagonal(const RigidElement& el) {
    Eigen::Matrix<double, 6, 1> M;
    M << el.m, el.m, el.m, el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2;  // (20)
    return M;
}

KineticBlock kineticBlock(const RigidElement& el, const Eigen::Matrix4d& V,
                          const Eigen::Matrix4d& W) {
    const double h1 = el.h1, h2 = el.h2, h3 = el.h3, m = el.m;
    // 1-based accessors so that the code reads like (21)–(22): V_ab = V[a][b]
    auto v = [&](int a, int b) { return V(a - 1, b - 1); };
    auto w = [&](int a, int b) { return W(a - 1, b - 1); };

    KineticBlock k;
    k.M = massDiagonal(el);

    // (21a) and (21b) share one pattern: x is V for B (times 2) and W for C
    auto fill = [&](Eigen::Matrix<double, 6, 6>& P, auto x, double scale) {
        P.setZero();
        for (int r = 1; r <= 3; ++r)
            for (int c = 1; c <= 3; ++c) P(r - 1, c - 1) = scale * m * x(c, r);
        P(3, 3) = scale * (h3 * x(2, 2) + h2 * x(3, 3));
        P(3, 4) = -scale * h3 * x(1, 2);
        P(3, 5) = -scale * h2 * x(1, 3);
        P(4, 3) = -scale * h3 * x(2, 1);
        P(4, 4) = scale * (h3 * x(1, 1) + h1 * x(3, 3));
        P(4, 5) = -scale * h1 * x(2, 3);
        P(5, 3) = -scale * h2 * x(3, 1);
        P(5, 4) = -scale * h1 * x(3, 2);
        P(5, 5) = scale * (h2 * x(1, 1) + h1 * x(2, 2));
    };
    fill(k.B, v, 2.0);
    fill(k.C, w, 1.0);

    // (22)
    k.F << m * w(4, 1), m * w(4, 2), m * w(4, 3),
           -h3 * w(3, 2) + h2 * w(2, 3),
            h3 * w(3, 1) - h1 * w(1, 3),
           -h2 * w(2, 1) + h1 * w(1, 2);
    return k;
}

}  // namespace rfem
