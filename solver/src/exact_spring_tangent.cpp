// δd = R_lᵀ(δx_p − δx_l) − Q[η_p]× δ_p + [d + η_l]× δ_l and δθ = E⁻¹(δ_p − Qᵀδ_l) (exact_sde.cpp),
// body increments δ = J(φ) δφ; the generalised forces −Bᵀ C B δ −Bᵀ C B δ act on q̈ through 1/m for the
// translations and J(φ)⁻¹ diag(1/I) for the rotations (exact_dynamics.cpp's Euler equations).
#include "exact_spring_tangent.hpp"

#include "exact_sde.hpp"
#include "planar_exact.hpp"
#include "rotation_vector.hpp"

namespace rfem {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat6x12 = Eigen::Matrix<double, 6, 12>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

// Bᵀ diag(w) Bq, by columns as vectors (Eigen's lazy product took a dot product per coefficient:
// ~2k instructions an SDE), in the dot products' order (t0 + (t2 + t4)) + (t1 + (t3 + t5)),
// t_k = (B_ki w_k) Bq_kj, so the values are the same to the bit. The columns of translations
// (δx_l, δx_p) have no θ rows in Bq: t3..t5 are zeros there, and drop out.
Mat12 weightedGram(const Mat6x12& B, const Eigen::Matrix<double, 6, 1>& w, const Mat6x12& Bq) {
    // W = Bᵀ diag(w) entry by entry (Eigen's assignment of the product was a call of its own)
    Eigen::Matrix<double, 12, 6> W;
    for (int k = 0; k < 6; ++k)
        for (int i = 0; i < 12; ++i) W(i, k) = B(k, i) * w[k];
    Mat12 K;
    for (int j = 0; j < 12; ++j) {
        auto t = [&](int k) { return W.col(k) * Bq(k, j); };
        const bool rotation = (j / 3) % 2 == 1;  // columns 3..5 (δ_l) and 9..11 (δ_p)
        if (rotation)
            K.col(j) = (t(0) + (t(2) + t(4))) + (t(1) + (t(3) + t(5)));
        else
            K.col(j) = (t(0) + t(2)) + t(1);
    }
    return K;
}

// The q̈ rows of a block: the bottom half of a Jacobian's 12 × 12, or an AccelerationRows block
auto accelerationRows(Eigen::Matrix<double, 12, 12>& b) { return b.bottomRows<6>(); }
auto accelerationRows(const Eigen::Matrix<double, 12, 12>& b) { return b.bottomRows<6>(); }
Eigen::Matrix<double, 6, 12>& accelerationRows(Eigen::Matrix<double, 6, 12>& b) { return b; }
const Eigen::Matrix<double, 6, 12>& accelerationRows(const Eigen::Matrix<double, 6, 12>& b) { return b; }
// blocks 0: lower, 1: diag, 2: upper
template <class Blocks>
auto& part(Blocks& J, int which) {
    return which == 0 ? J.lower : which == 1 ? J.diag : J.upper;
}

// addExactSpringTangent into J, or with `base`, into J's q̈ rows taken from base's as each block is
// first reached (the copy and the sum in one pass over the blocks); J and base a BlockJacobian or
// AccelerationRows each
template <class Base, class Out>
void springTangent(const Model& model, const double* y, double sign, const Base* base, Out& J) {
    const LinkDivision& div = model.division();
    const SdeRotation measure = model.definition().sdeRotation;
    const int n = div.n;
    // per RFE 0..n: pose, J(φ), and the map of body-axis wrenches to q̈ rows
    // per thread, so that a turn allocates nothing
    thread_local std::vector<ElementPose> pose;
    thread_local std::vector<Mat3> jr, torqueToPhidd;
    thread_local std::vector<double> forceToUdd;  // sign/m, formed once (a division per block stalled the scatter)
    pose.assign(n + 1, ElementPose{});
    forceToUdd.assign(n + 1, 0.0);
    jr.assign(n + 1, Mat3::Identity());
    torqueToPhidd.assign(n + 1, Mat3::Zero());
    for (int i = 1; i <= n; ++i) {
        const double* q = y + 12 * (i - 1);
        const RotationVectorMaps maps = rotationVectorMaps(Vec3(q[3], q[4], q[5]));
        pose[i].turn = maps.turn;
        pose[i].R = Mat3::Identity() + pose[i].turn;
        pose[i].u = Vec3(q[0], q[1], q[2]);
        jr[i] = maps.J;
        const RigidElement& el = div.elements[i];
        const Vec3 inertia(el.h2 + el.h3, el.h1 + el.h3, el.h1 + el.h2);
        torqueToPhidd[i] = maps.Jinv * inertia.cwiseInverse().asDiagonal();
        forceToUdd[i] = sign / el.m;
    }
    for (int s = 1; s <= n; ++s) {
        const SpringDampingElement& sde = div.springs[s - 1];
        const int l = s - 1, p = s;
        const ElementPose &L = pose[l], &P = pose[p];
        const Mat3 Q = L.R.transpose() * P.R;
        const ExactSdeDeformation def = exactSdeDeformation(sde, L, P, measure);
        const Mat3 Einv =
            measure == SdeRotation::EulerXyz ? eulerXyzRateMatrix(def.theta) : rightJacobianInverse(def.theta);
        // B: rows (d, θ), columns (δx_l, δ_l, δx_p, δ_p)
        // block by block (a whole zeroing and a whole copy below were memset and memcpy calls
        // of their own: their start-up cost was a quarter of this function's time)
        Mat6x12 B;
        B.block<3, 3>(3, 0).setZero();
        B.block<3, 3>(3, 6).setZero();
        B.block<3, 3>(0, 0) = -L.R.transpose();
        B.block<3, 3>(0, 3) = crossMatrix(def.d + vec(sde.etaL));
        B.block<3, 3>(0, 6) = L.R.transpose();
        B.block<3, 3>(0, 9) = -Q * crossMatrix(vec(sde.etaP));
        B.block<3, 3>(3, 3) = -Einv * Q.transpose();
        B.block<3, 3>(3, 9) = Einv;
        // the columns to the state's coordinates, δ = J(φ) δφ (RFE 0 is clamped: its columns
        // drop out); the rows stay conjugate to δ, as the torques of the Euler equations are
        Mat6x12 Bq;
        Bq.block<6, 3>(0, 0) = B.block<6, 3>(0, 0);
        Bq.block<6, 3>(0, 6) = B.block<6, 3>(0, 6);
        Bq.block<6, 3>(0, 3) = B.block<6, 3>(0, 3) * jr[l];
        Bq.block<6, 3>(0, 9) = B.block<6, 3>(0, 9) * jr[p];
        Eigen::Matrix<double, 6, 1> stiffness, damping;
        stiffness << vec(sde.c), vec(sde.k);
        damping << vec(sde.dc), vec(sde.dk);
        // with a base, the blocks SDE s reaches first (every one but diag[l − 1], which SDE s − 1
        // reached as its p's) start from base's q̈ rows
        if (base) {
            auto start = [&](int which, int k) { accelerationRows(part(J, which)[k]) = accelerationRows(part(*base, which)[k]); };
            if (l > 0) start(2, l - 1), start(0, p - 1);
            start(1, p - 1);
        }
        // the generalised forces on (δx, δ) are −K δq; their rows to q̈ of RFE r, into the
        // columns of q (column0 = 0: the springs' K) or of q̇ (6: the dampers')
        auto scatter = [&](const Eigen::Matrix<double, 12, 12>& K, int column0) {
            for (int r = 0; r < 2; ++r) {
                const int rfe = r == 0 ? l : p;
                if (rfe == 0) continue;
                for (int c = 0; c < 2; ++c) {
                    const int col = c == 0 ? l : p;
                    if (col == 0) continue;
                    auto&& rows =
                        accelerationRows(col == rfe ? J.diag[rfe - 1] : (col < rfe ? J.lower[rfe - 1] : J.upper[rfe - 1]));
                    const auto k = K.block<6, 6>(6 * r, 6 * c);
                    rows.template block<3, 6>(0, column0) -= forceToUdd[rfe] * k.topRows<3>();
                    // T k's rotation rows from k's entries one by one: K was just written in
                    // packets of rows (0, 1), (2, 3), (4, 5), and Eigen's product read packets of
                    // rows (3, 4), which stalled. Its sums: rows 0, 1 ((a0 + a1) + a2), row 2
                    // a0 + (a1 + a2), a_m = sign T_im k_m (the same values to the bit)
                    const Mat3 T = sign * torqueToPhidd[rfe];
                    for (int j = 0; j < 6; ++j) {
                        const double k0 = k(3, j), k1 = k(4, j), k2 = k(5, j);
                        for (int i = 0; i < 2; ++i)
                            rows(3 + i, column0 + j) -= (T(i, 0) * k0 + T(i, 1) * k1) + T(i, 2) * k2;
                        rows(5, column0 + j) -= T(2, 0) * k0 + (T(2, 1) * k1 + T(2, 2) * k2);
                    }
                }
            }
        };
        scatter(weightedGram(B, stiffness, Bq), 0);
        // an SDE without dampers (the usual case) adds no velocity tangent
        if (!damping.isZero(0.0)) scatter(weightedGram(B, damping, Bq), 6);
    }
}

// J's q̈ rows = base's, every block
template <class Base, class Out>
void copyAccelerationRows(const Base& base, Out& J) {
    for (int which = 0; which < 3; ++which)
        for (size_t k = 0; k < part(base, which).size(); ++k)
            accelerationRows(part(J, which)[k]) = accelerationRows(part(base, which)[k]);
}

// setExactSpringTangent into a whole Jacobian, from whole blocks or kept rows
template <class Base>
void setIntoJacobian(const Model& model, const double* y, double sign, const Base& base, BlockJacobian& J) {
    if (model.isPlanarView()) {
        copyAccelerationRows(base, J);
        return addPlanarExactSpringTangent(model, y, sign, J);
    }
    springTangent(model, y, sign, &base, J);
}

}  // namespace

void addExactSpringTangent(const Model& model, const double* y, double sign, BlockJacobian& J) {
    // a planar view's state and blocks are the in-plane ones, not the 12n this reads
    if (model.isPlanarView()) return addPlanarExactSpringTangent(model, y, sign, J);
    springTangent(model, y, sign, static_cast<const BlockJacobian*>(nullptr), J);
}

void setExactSpringTangent(const Model& model, const double* y, double sign, const BlockJacobian& base, BlockJacobian& J) {
    setIntoJacobian(model, y, sign, base, J);
}

void setExactSpringTangent(const Model& model, const double* y, double sign, const AccelerationRows& base, BlockJacobian& J) {
    setIntoJacobian(model, y, sign, base, J);
}

void setExactSpringTangent(const Model& model, const double* y, double sign, const BlockJacobian& base, AccelerationRows& J) {
    for (int which = 0; which < 3; ++which) part(J, which).resize(part(base, which).size());
    if (model.isPlanarView()) {  // the planar tangent is added to whole blocks
        BlockJacobian whole = base;
        addPlanarExactSpringTangent(model, y, sign, whole);
        return copyAccelerationRows(whole, J);
    }
    // the blocks no SDE reaches (springTangent takes the others' rows from base as it goes)
    const size_t n = base.diag.size();
    if (n > 0) J.lower[0] = accelerationRows(base.lower[0]), J.upper[n - 1] = accelerationRows(base.upper[n - 1]);
    springTangent(model, y, sign, &base, J);
}

}  // namespace rfem
