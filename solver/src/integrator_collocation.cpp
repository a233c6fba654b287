// Implicit three-stage collocation methods on a fixed step that may span many output
// intervals, for links whose response is carried by their low modes while the stiff axial and
// shear modes (ω_max h ≫ 1) are barely excited:
//   gauss6  Gauss–Legendre: order 6, A-stable and symmetric: no numerical damping at any
//           frequency, quadratic invariants (the energy of a linear undamped link) conserved;
//   radau5  Radau IIA: order 5, L-stable, stiffly accurate: damps what it cannot resolve.
//
// The equations are of second order, q̈ = a(t, q, q̇), so the unknowns are the stage velocity
// increments Z_i = V_i − v0 alone: the stage positions follow exactly, Q_i = q0 + h c_i v0 +
// h Σ_j a_ij Z_j, and the stages solve Z = h (A ⊗ I) a(Q, V). Simplified Newton with a frozen
// Jacobian (A_q = ∂a/∂q, A_v = ∂a/∂q̇ of Model::stateJacobian), as in Hairer & Wanner's RADAU5
// (Solving ODEs II, IV.8) but on half the unknowns: with T⁻¹A⁻¹T = Λ = [[γ, 0, 0], [0, α, β],
// [0, −β, α]] and W = (T⁻¹ ⊗ I) Z, the 3 × 6n system splits into S(c) = I − c A_v − c² A_q for
// the real c = h/γ and the complex c = h/μ, μ = α − iβ: the block-tridiagonal matrices of
// newton_system.hpp. They are kept over many steps and refreshed only when the iteration slows
// down. Each step's stages are predicted by extrapolating the last step's collocation polynomial.
// On the exact variant the stiff springs' blocks turn with the elements (exact_spring_tangent.hpp):
// there the matrix is J − T taken once, plus T at each step's predicted middle stage.
//
// Outputs between steps come from the quintic Hermite interpolant of (q, q̇, q̈) at both ends of
// the step, whereas the collocation polynomial itself is only O(h⁴) between the nodes. q and q̇
// at the ends are the method's (O(h^p)); q̈ is the collocation polynomial's slope there, O(h³)
// but weighted by h² in the interpolant, so the outputs are within O(h⁵) of the nodes' accuracy
// at no cost (for radau5 it is exactly f(y1), its last node being the step's end).
#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <sstream>
#include <vector>

#include "exact_spring_tangent.hpp"
#include "newton_system.hpp"
#include "packet_pair.hpp"
#include "real_complex_eigen.hpp"
#include "stepper.hpp"

namespace rfem {
namespace {

constexpr int kMaxNewtonIterations = 8;
constexpr double kDivergingRate = 0.9;  // contraction per iteration taken as divergence
constexpr double kFirstRateLimit = 4.0; // the first correction, with a fresh matrix, may grow this much
constexpr double kRestartRate = 0.5;    // slower than this within a step: new J, step again
constexpr double kRefreshRate = 0.25;   // a step contracting slower refreshes J for the next
constexpr double kTurnRate = 0.1;  // a step contracting slower turns J for the next
constexpr int kMaxHalvings = 10;        // steps down to h/1024 where Newton fails at h
constexpr int kMaxHold = 256;           // the most steps a shortened step is held before it grows

// A three-stage collocation method: its nodes c and matrix A, the transformation of A⁻¹ and the
// predictor of the next stages.
struct CollocationMethod {
    const char* name = "";
    double c[3] = {};
    Eigen::Matrix3d A, Ainv, T, Tinv;
    double gamma = 0.0, alpha = 0.0, beta = 0.0;  // eigenvalues γ and α ± iβ of A⁻¹
    Eigen::Matrix3d lambda;                       // Λ = T⁻¹A⁻¹T
    Eigen::Vector3d end;                          // y1 = y0 + Σ end_j Z_j (the polynomial at s = 1)
    Eigen::Vector3d slope;                        // ẏ1 ≈ Σ slope_j Z_j / h (its derivative at s = 1)
    // the end of the positions' polynomial from Z alone: q1 = q0 + Σ_j end_j (Q_j − q0)
    // = q0 + h (Σ_k endA_k Z_k + endC v0), endA = endᵀA and endC = end · c
    Eigen::Vector3d endA;
    double endC = 0.0;
    Eigen::Matrix3d predictor;                    // next step's Z_i ≈ Σ_j predictor_ij Z_j (same step)
    Eigen::Matrix3d stagePredictor;               // the stage predictor's (stagePredictorMatrix)
    // the exact variant: a turned matrix slower than this is replaced by a full Jacobian for the
    // next step (slower than kRefreshRate alone, it is turned again). Measured on WII, radau5 at
    // 0.7 against 0.25: 20 Jacobians instead of 68 at n = 60 (Newton iterations 1508, 1507), 34
    // instead of 59 at n = 6, dt 90 ms, and fewer instructions at dt 50, 80 and 90 ms (at 0.9 it
    // iterates more at n = 6, dt 50 and 80 ms); gauss6 at n = 60 does not (1073 rejected steps
    // against 272 at 0.9), so it keeps kRefreshRate
    double slowTurnRate = kRefreshRate;
    bool lStable = false;  // R(∞) = 0: the stiff modes are damped (radau5)

    // the collocation polynomial of a step, u(s) = y0 + Σ_j L_j(s) Z_j on the nodes {0, c_j}
    double lagrange(int j, double s) const {
        double value = s / c[j];
        for (int k = 0; k < 3; ++k)
            if (k != j) value *= (s - c[k]) / (c[j] - c[k]);
        return value;
    }

    // continued into a next step r times as long: Z_i ≈ u(1 + r c_i) − u(1)
    Eigen::Matrix3d predictorFor(double r) const {
        Eigen::Matrix3d P;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) P(i, j) = lagrange(j, 1.0 + r * c[i]) - end[j];
        return P;
    }
    // The quadratic through the last step's stage velocities V_j = v0' + Z'_j alone (not through
    // v0' or the step's end), continued into a next step as long: V_i ≈ Σ_j ℓ_j(1 + c_i) V_j, so
    // that Z_i ≈ Σ_j ℓ_j(1 + c_i) Z'_j + v0' − v0 (the ℓ_j sum to 1). See CollocationStepper::predict
    // (used at full steps after full steps only).
    Eigen::Matrix3d stagePredictorMatrix() const {
        Eigen::Matrix3d P;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                double l = 1.0;
                for (int k = 0; k < 3; ++k)
                    if (k != j) l *= (1.0 + c[i] - c[k]) / (c[j] - c[k]);
                P(i, j) = l;
            }
        return P;
    }

    CollocationMethod(const char* methodName, const double (&nodes)[3], const Eigen::Matrix3d& matrix,
                      double slowTurn = kRefreshRate, bool lStableMethod = false)
        : name(methodName), A(matrix), slowTurnRate(slowTurn), lStable(lStableMethod) {
        for (int i = 0; i < 3; ++i) c[i] = nodes[i];
        Ainv = A.inverse();
        // A⁻¹ w = (α + iβ) w, w = a + ib, gives A⁻¹a = αa − βb and A⁻¹b = βa + αb: with
        // T = [v, a, b] (v the real eigenvector), A⁻¹T = TΛ as in the header comment
        const RealComplexEigen e = realComplexEigen(Ainv);  // ok for both methods' A
        gamma = e.gamma, alpha = e.alpha, beta = e.beta;
        T = e.T;
        Tinv = T.inverse();
        lambda << gamma, 0.0, 0.0, 0.0, alpha, beta, 0.0, -beta, alpha;
        // the derivative of u at s = 1 by the product rule over the factors s/c_j and (s − c_k)/(c_j − c_k)
        auto lagrangeSlope = [&](int j, double s) {
            double sum = 0.0;
            for (int m = -1; m < 3; ++m) {
                if (m == j) continue;
                double term = m < 0 ? 1.0 / c[j] : 1.0 / (c[j] - c[m]);  // the derivative of factor m
                if (m >= 0) term *= s / c[j];
                for (int k = 0; k < 3; ++k)
                    if (k != j && k != m) term *= (s - c[k]) / (c[j] - c[k]);
                sum += term;
            }
            return sum;
        };
        for (int j = 0; j < 3; ++j) end[j] = lagrange(j, 1.0), slope[j] = lagrangeSlope(j, 1.0);
        endA = A.transpose() * end;
        for (int j = 0; j < 3; ++j) endC += end[j] * c[j];
        predictor = predictorFor(1.0);
        stagePredictor = stagePredictorMatrix();
    }
};

const CollocationMethod& gaussLegendre() {
    static const CollocationMethod method = [] {
        const double r = std::sqrt(15.0);
        Eigen::Matrix3d A;
        A << 5.0 / 36.0, 2.0 / 9.0 - r / 15.0, 5.0 / 36.0 - r / 30.0,
             5.0 / 36.0 + r / 24.0, 2.0 / 9.0, 5.0 / 36.0 - r / 24.0,
             5.0 / 36.0 + r / 30.0, 2.0 / 9.0 + r / 15.0, 5.0 / 36.0;
        return CollocationMethod("gauss6", {0.5 - r / 10.0, 0.5, 0.5 + r / 10.0}, A);
    }();
    return method;
}

const CollocationMethod& radauIIA() {
    static const CollocationMethod method = [] {
        const double r = std::sqrt(6.0);
        Eigen::Matrix3d A;
        A << (88.0 - 7.0 * r) / 360.0, (296.0 - 169.0 * r) / 1800.0, (-2.0 + 3.0 * r) / 225.0,
             (296.0 + 169.0 * r) / 1800.0, (88.0 + 7.0 * r) / 360.0, (-2.0 - 3.0 * r) / 225.0,
             (16.0 - r) / 36.0, (16.0 + r) / 36.0, 1.0 / 9.0;
        return CollocationMethod("radau5", {(4.0 - r) / 10.0, (4.0 + r) / 10.0, 1.0}, A, 0.7, true);
    }();
    return method;
}

using Stages = Eigen::Matrix<double, Eigen::Dynamic, 3>;

// out = X Mᵀ for stages X (columns): out_j = Σ_k M_jk X_k, as three vectorised column sums
// (Eigen's general product has a large overhead at 3 columns). out must not be X.
void combine(const Stages& X, const Eigen::Matrix3d& M, Stages& out) {
    for (int j = 0; j < 3; ++j) out.col(j) = M(j, 0) * X.col(0) + M(j, 1) * X.col(1) + M(j, 2) * X.col(2);
}

// The Newton iteration's per-coordinate work runs in a few fused passes over pairs of
// coordinates (one SSE packet: the same operations in the same order as column by column, so the
// same results to the bit), reading and writing the stage states in the model's interleaved
// order: coordinate d = 6b + j sits at 12b + j (q) and 12b + 6 + j (q̇) of a state (packet_pair.hpp).
class CollocationStepper final : public Stepper {
public:
    CollocationStepper(const CollocationMethod& method, const Model& model, const SolverOptions& options,
                       double outputInterval, const double* y0)
        : method_(method), model_(model), options_(options), dofs_(model.dofs()),
          // the turning tangent: on the full model's blocks or a planar view's (planar_exact.cpp)
          turning_(model.variant() == Variant::Exact),
          stagePrediction_(turning_ && !method.lStable) {
        // steps of solver.dt, outputs interpolated between them; a dt below the output interval
        // is rounded to divide it, as for the other fixed-step methods
        h_ = options.dt >= outputInterval ? options.dt : outputInterval / std::ceil(outputInterval / options.dt - 1e-9);
        for (auto* v : {&q0_, &v0_, &a0_, &q1_, &v1_, &a1_, &scaleQ_, &scaleV_}) v->setZero(dofs_);
        for (auto* m : {&zq_, &zv_, &zvLast_, &w_, &dw_}) m->setZero(dofs_, 3);
        state_.setZero(2 * dofs_);
        rate_.setZero(2 * dofs_);
        for (int i = 0; i < 3; ++i) stageStates_[i].setZero(2 * dofs_), stageRates_[i].setZero(2 * dofs_);
        restartFrom(0.0, y0);
    }

    void advanceTo(double tout, double* y) override {
        while (t1_ < tout - 1e-12 * std::max(1.0, std::abs(tout))) step();
        interpolate(tout, y);
    }

    RunStats stats() const override { return stats_; }

    void restartFrom(double t, const double* y) override {
        // a new step grid from t (the last step may have run past it), no predictor history,
        // and a new Jacobian: the coordinates may have changed
        origin_ = t1_ = t;
        ticks_ = 0;
        level_ = 0;
        holdSteps_ = 0, holdLength_ = 1, grownNow_ = false;
        lastStep_ = h_;
        split(y, q1_, v1_);
        a1_ = acceleration(t, q1_, v1_);
        zvLast_.setZero();
        predictorHistory_ = false;
        refreshNeeded_ = true;
        turnWasSlow_ = true;
    }

private:
    // the model's interleaved state [q_1, q̇_1, q_2, …] from q and q̇, and back
    void interleave(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
        for (int i = 0; i < dofs_ / 6; ++i) {
            state_.segment<6>(12 * i) = q.segment<6>(6 * i);
            state_.segment<6>(12 * i + 6) = v.segment<6>(6 * i);
        }
    }
    void split(const double* y, Eigen::VectorXd& q, Eigen::VectorXd& v) const {
        for (int i = 0; i < dofs_ / 6; ++i) {
            q.segment<6>(6 * i) = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(y + 12 * i);
            v.segment<6>(6 * i) = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(y + 12 * i + 6);
        }
    }

    // q̈ = a(t, q, q̇) into `out`
    template <class Out>
    void accelerationInto(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Out&& out) {
        interleave(q, v);
        model_.stateDerivative(t, state_.data(), rate_.data());
        ++stats_.rhsEvaluations;
        for (int i = 0; i < dofs_ / 6; ++i) out.template segment<6>(6 * i) = rate_.segment<6>(12 * i + 6);
    }
    Eigen::VectorXd acceleration(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
        Eigen::VectorXd a(dofs_);
        accelerationInto(t, q, v, a);
        return a;
    }

    // the state at the predicted middle stage (after the predictor has set Z), into state_
    double interleavePredictedStage(double h) {
        stagePositions(h);
        q1_ = q0_ + zq_.col(1);  // scratch: the step's end is written after its Newton iteration
        v1_ = v0_ + zv_.col(1);
        interleave(q1_, v1_);
        return t0_ + method_.c[1] * h;
    }

    // a new Jacobian: at (t0, y0), or where the turning blocks are kept apart at the predicted
    // middle stage (a Jacobian at y0 misses their turn over half a step)
    void refreshJacobian(double h) {
        if (turning_) {
            const double t = interleavePredictedStage(h);
            model_.stateJacobian(t, state_.data(), jacobian_);
            setExactSpringTangent(model_, state_.data(), -1.0, jacobian_, soft_);
        } else {
            interleave(q0_, v0_);
            model_.stateJacobian(t0_, state_.data(), jacobian_);
        }
        ++stats_.jacobianEvaluations;
        jacobianFresh_ = true;
        refreshNeeded_ = false;
        factor(h);
    }

    // the kept J − T with T at this step's predicted middle stage. T lies in the q̈ rows (the
    // bottom half of every block), so only those are taken from soft_, block by block as the
    // tangent reaches them: the kinematic rows of jacobian_ are soft_'s already (a whole copy
    // moved 200 kB per turn at n = 60: 3 % of WII's exact run; a separate copy of the q̈ rows
    // still cost 2.5 % of its CPU)
    void turnJacobian(double h) {
        interleavePredictedStage(h);
        setExactSpringTangent(model_, state_.data(), 1.0, soft_, jacobian_);
        factor(h);
        turnedNow_ = true;
    }

    // the iteration matrices S(h/γ), S(h/μ) of the current Jacobian for steps of h
    void factor(double h) {
        const double c = h / method_.gamma;
        const std::complex<double> cc = h / std::complex<double>(method_.alpha, -method_.beta);
        realSystem_.factor(jacobian_, c, c * c);
        complexSystem_.factor(jacobian_, cc, cc * cc);
        factoredStep_ = h;
    }

    // stage positions from the velocity increments: Q_i − q0 = h c_i v0 + h Σ_j a_ij Z_j
    void stagePositions(double h) {
        const CollocationMethod& m = method_;
        for (int i = 0; i < 3; ++i)
            zq_.col(i) = h * (m.A(i, 0) * zv_.col(0) + m.A(i, 1) * zv_.col(1) + m.A(i, 2) * zv_.col(2) + m.c[i] * v0_);
    }

    // The method's constants for steps of h, each broadcast into a packet once per solve
    struct Packets {
        Pair T[3][3], Tinv[3][3], A[3][3], hA[3][3], c[3], h;
        Pair lambda00, lambda11, lambda12, lambda21, lambda22, cReal, cr, ci;
    };
    void broadcast(double h, Packets& p) const {
        const CollocationMethod& m = method_;
        const Eigen::Matrix3d lambda = m.lambda / h, hA = h * m.A;
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                p.T[i][j] = Pair::Constant(m.T(i, j)), p.Tinv[i][j] = Pair::Constant(m.Tinv(i, j));
                p.A[i][j] = Pair::Constant(m.A(i, j)), p.hA[i][j] = Pair::Constant(hA(i, j));
            }
            p.c[i] = Pair::Constant(m.c[i]);
        }
        p.h = Pair::Constant(h);
        p.lambda00 = Pair::Constant(lambda(0, 0)), p.lambda11 = Pair::Constant(lambda(1, 1));
        p.lambda12 = Pair::Constant(lambda(1, 2)), p.lambda21 = Pair::Constant(lambda(2, 1));
        p.lambda22 = Pair::Constant(lambda(2, 2));
        const std::complex<double> cComplex = h / std::complex<double>(m.alpha, -m.beta);
        p.cReal = Pair::Constant(h / m.gamma), p.cr = Pair::Constant(cComplex.real()), p.ci = Pair::Constant(cComplex.imag());
    }

    // The vectors one Newton solve reads and writes, as plain pointers taken once: stores through
    // them cannot move the pointers, which the members' would have to be loaded again after each
    struct Streams {
        double *zv[3], *w[3], *dw[3], *stage[3];
        const double *f[3], *q0, *v0, *scaleQ, *scaleV;
    };
    Streams streams() {
        Streams at;
        for (int i = 0; i < 3; ++i) {
            at.zv[i] = zv_.col(i).data(), at.w[i] = w_.col(i).data(), at.dw[i] = dw_.col(i).data();
            at.stage[i] = stageStates_[i].data(), at.f[i] = stageRates_[i].data() + 6;
        }
        at.q0 = q0_.data(), at.v0 = v0_.data(), at.scaleQ = scaleQ_.data(), at.scaleV = scaleV_.data();
        return at;
    }
    // the stage states (q0 + Q_i − q0, v0 + Z_i; Q_i − q0 as stagePositions) at coordinates d, d + 1
    // (state index s) from Z there
    static void writeStages(const Packets& p, const Streams& at, int d, int s, const Pair& Z0, const Pair& Z1,
                            const Pair& Z2) {
        const Pair V0 = loadPair(at.v0 + d), Q0 = loadPair(at.q0 + d);
        const Pair* Z[3] = {&Z0, &Z1, &Z2};
        for (int i = 0; i < 3; ++i) {
            storePair(at.stage[i] + s, Q0 + p.h * (p.A[i][0] * Z0 + p.A[i][1] * Z1 + p.A[i][2] * Z2 + p.c[i] * V0));
            storePair(at.stage[i] + s + 6, V0 + *Z[i]);
        }
    }
    // the stage states moved by ΔQ_i, ΔZ_i at coordinates d, d + 1 (state index s)
    static void moveStages(const Streams& at, int s, const Pair (&dq)[3], const Pair (&dz)[3]) {
        for (int i = 0; i < 3; ++i) {
            double* state = at.stage[i] + s;
            storePair(state, loadPair(state) + dq[i]);
            storePair(state + 6, loadPair(state + 6) + dz[i]);
        }
    }

    // Simplified Newton on the stage equations from the predicted Z; false if it diverges or
    // stalls. `slowest` is the slowest contraction seen.
    bool solveStages(double h, double& slowest) {
        const CollocationMethod& m = method_;
        Packets p;
        broadcast(h, p);
        const int blocks = dofs_ / 6;
        const Streams at = streams();
        double* const* zv = at.zv;
        double* const* w = at.w;
        double* const* dw = at.dw;
        const double* const* f = at.f;
        // stages are the columns of 6n × 3 matrices: W = (T⁻¹ ⊗ I) Z is Z T⁻ᵀ; and the first stages
        for (int b = 0; b < blocks; ++b)
            for (int j = 0; j < 6; j += 2) {
                const int d = 6 * b + j, s = 12 * b + j;
                const Pair Z0 = loadPair(zv[0] + d), Z1 = loadPair(zv[1] + d), Z2 = loadPair(zv[2] + d);
                for (int k = 0; k < 3; ++k) storePair(w[k] + d, p.Tinv[k][0] * Z0 + p.Tinv[k][1] * Z1 + p.Tinv[k][2] * Z2);
                writeStages(p, at, d, s, Z0, Z1, Z2);
            }
        double previous = 0.0;
        slowest = 0.0;
        for (int it = 0; it < kMaxNewtonIterations; ++it) {
            for (int i = 0; i < 3; ++i) {
                model_.stateDerivative(t0_ + m.c[i] * h, stageStates_[i].data(), stageRates_[i].data());
                ++stats_.rhsEvaluations;
            }
            ++stats_.newtonIterations;
            // right-hand sides of the transformed system, (T⁻¹ ⊗ I) F − (Λ/h) W, times h/γ and h/μ
            const auto& Ti = p.Tinv;
            for (int b = 0; b < blocks; ++b)
                for (int j = 0; j < 6; j += 2) {
                    const int d = 6 * b + j, s = 12 * b + j;
                    const Pair F0 = loadPair(f[0] + s), F1 = loadPair(f[1] + s), F2 = loadPair(f[2] + s);
                    const Pair W0 = loadPair(w[0] + d), W1 = loadPair(w[1] + d), W2 = loadPair(w[2] + d);
                    const Pair r0 = Ti[0][0] * F0 + Ti[0][1] * F1 + Ti[0][2] * F2 - p.lambda00 * W0;
                    const Pair r1 = Ti[1][0] * F0 + Ti[1][1] * F1 + Ti[1][2] * F2 - (p.lambda11 * W1 + p.lambda12 * W2);
                    const Pair r2 = Ti[2][0] * F0 + Ti[2][1] * F1 + Ti[2][2] * F2 - (p.lambda21 * W1 + p.lambda22 * W2);
                    storePair(dw[0] + d, p.cReal * r0);
                    storePair(dw[1] + d, p.cr * r1 - p.ci * r2);
                    storePair(dw[2] + d, p.cr * r2 + p.ci * r1);
                }
            solveReducedTogether(realSystem_, dw[0], complexSystem_, dw[1], dw[2]);
            // W += ΔW, Z += ΔZ = (T ⊗ I) ΔW; ΔQ = h (A ⊗ I) ΔZ. The norm of both corrections in
            // units of the tolerances (`probe` turns NaN where a correction is not finite), and
            // the next iteration's stages, moved by the corrections (not formed again from Z)
            const auto &T = p.T, &hA = p.hA;
            Pair largest = Pair::Zero(), probe = Pair::Zero();
            for (int b = 0; b < blocks; ++b)
                for (int j = 0; j < 6; j += 2) {
                    const int d = 6 * b + j, s = 12 * b + j;
                    const Pair D0 = loadPair(dw[0] + d), D1 = loadPair(dw[1] + d), D2 = loadPair(dw[2] + d);
                    storePair(w[0] + d, loadPair(w[0] + d) + D0);
                    storePair(w[1] + d, loadPair(w[1] + d) + D1);
                    storePair(w[2] + d, loadPair(w[2] + d) + D2);
                    const Pair dz0 = T[0][0] * D0 + T[0][1] * D1 + T[0][2] * D2;
                    const Pair dz1 = T[1][0] * D0 + T[1][1] * D1 + T[1][2] * D2;
                    const Pair dz2 = T[2][0] * D0 + T[2][1] * D1 + T[2][2] * D2;
                    storePair(zv[0] + d, loadPair(zv[0] + d) + dz0);
                    storePair(zv[1] + d, loadPair(zv[1] + d) + dz1);
                    storePair(zv[2] + d, loadPair(zv[2] + d) + dz2);
                    const Pair sv = loadPair(at.scaleV + d), sq = loadPair(at.scaleQ + d);
                    largest = largest.max(dz0.abs() * sv).max(dz1.abs() * sv).max(dz2.abs() * sv);
                    probe += (dz0 + dz1 + dz2) * 0.0;
                    const Pair dq0 = hA[0][0] * dz0 + hA[0][1] * dz1 + hA[0][2] * dz2;
                    const Pair dq1 = hA[1][0] * dz0 + hA[1][1] * dz1 + hA[1][2] * dz2;
                    const Pair dq2 = hA[2][0] * dz0 + hA[2][1] * dz1 + hA[2][2] * dz2;
                    largest = largest.max(dq0.abs() * sq).max(dq1.abs() * sq).max(dq2.abs() * sq);
                    moveStages(at, s, {dq0, dq1, dq2}, {dz0, dz1, dz2});
                }
            const double norm = largest.maxCoeff() + probe.sum();
            if (!std::isfinite(norm)) return false;
            // converged when the next correction, by the observed contraction, is within the
            // tolerances; at the first iteration, with no rate yet, when this correction is
            if (it == 0) {
                if (norm <= 1.0) return true;
            } else {
                const double rate = norm / previous;
                slowest = std::max(slowest, rate);
                // with a stale matrix, slow contraction asks for a new one; with a fresh one the
                // first correction may not contract yet (it fixes the stiff components, and the
                // soft ones follow), so divergence is judged from the second rate on
                if (!jacobianFresh_ && !turnedNow_ && rate > kRestartRate) return false;
                if (rate >= (it == 1 ? kFirstRateLimit : kDivergingRate)) return false;
                if (rate < 1.0 && rate / (1.0 - rate) * norm <= 1.0) return true;
            }
            previous = norm;
        }
        return false;
    }

    // The stages' first guess, from the last step's (none after a restart: Z = 0). As a rule the
    // collocation polynomial continued, Z_i ≈ u(1 + r c_i) − u(1), of order h⁴. But gauss6 damps
    // nothing (R(∞) = −1): the stiff axial and shear modes keep a numerical oscillation at the
    // step's own frequency, which flips the sign of their share of v at each step's end while the
    // stages stay near their quasi-static values. The continued polynomial runs through that end
    // and misses those stages by the oscillation's size; on the paper's model, whose stiff springs
    // are constant, one Newton iteration removes such a miss, but on the exact variant the
    // turning springs pump the oscillation and one matrix for all stages cannot follow their turn
    // (WII at n = 60: a median first correction of 4000–30000 in units of the tolerances against
    // 70–140 with radau5; 272 shortened steps, 477 Jacobians, 5550 iterations). So gauss6 on the
    // exact variant continues the quadratic through the stage velocities alone (order h³ for the
    // soft modes, quasi-static for the stiff ones): there no step shortened, 43 Jacobians and
    // 1763 iterations. At full steps after full steps only: where steps are shortened the motion
    // is violent, and the higher order of the continued polynomial is what Newton needs there.
    bool stagePredicted(double h) const {
        return stagePrediction_ && predictorHistory_ && !extrapolateThisStep_ && level_ == 0 && h == lastStep_;
    }
    void predict(double h) {
        if (stagePredicted(h)) {
            combine(zvLast_, method_.stagePredictor, zv_);
            // + v0' − v0: v1_ holds the last step's start until this step ends (step() swapped them)
            for (int i = 0; i < 3; ++i) zv_.col(i) += v1_ - v0_;
        } else {
            const double r = h / lastStep_;
            combine(zvLast_, r == 1.0 ? method_.predictor : method_.predictorFor(r), zv_);
        }
    }

    // One step from t1 on: of h when Newton converges there (with the frozen matrix, else with a
    // new one), else of h/2, h/4, ... down to h/2^kMaxHalvings; a shortened step grows back, a
    // level at a time, once it is on the grid of the longer one again and has been held for
    // holdLength_ steps (1, doubled at each failure right after growing back, halved at each
    // growth that holds). Growing back at once, the WI deployment under gravity on the exact
    // variant failed again at every other step (radau5: 10504 steps, 11150 rejected, 1.34 s;
    // gauss6 failed at t = 27.1 s); held, radau5 takes 13623 steps, 978 rejected, 0.5 s, and
    // gauss6 runs through.
    void step() {
        // the new step starts where the last one ended
        t0_ = t1_;
        q0_.swap(q1_), v0_.swap(v1_), a0_.swap(a1_);
        double h = 0.0;
        for (;;) {
            h = std::ldexp(h_, -level_);
            // inverse error weights; a velocity correction counts as the displacement it makes in
            // a step (an overestimate for the stiff modes, whose amplitude it changes by Δv/ω ≪ hΔv)
            {
                const Pair atol = Pair::Constant(options_.atol), rtol = Pair::Constant(options_.rtol);
                const Pair rtolH = Pair::Constant(options_.rtol * h), hh = Pair::Constant(h), one = Pair::Ones();
                for (int d = 0; d < dofs_; d += 2) {
                    storePair(scaleQ_.data() + d, one / (atol + rtol * loadPair(q0_.data() + d).abs()));
                    storePair(scaleV_.data() + d, hh / (atol + rtolH * loadPair(v0_.data() + d).abs()));
                }
            }
            predict(h);
            // a slow matrix is first turned to this step where its stiff blocks turn (no
            // right-hand side), and replaced only if the turned one was slow as well
            bool turned = false;
            turnedNow_ = false;
            if (turning_ && (refreshNeeded_ ? !turnWasSlow_ : lastSlowest_ > kTurnRate)) {
                turnJacobian(h);
                turned = true;
            } else if (refreshNeeded_) {
                refreshJacobian(h);
            } else if (h != factoredStep_) {
                factor(h);
            }
            double slowest = 0.0;
            bool converged = solveStages(h, slowest);
            if (!converged && !jacobianFresh_ && turning_ && !turned) {
                ++stats_.rejectedSteps;  // the frozen matrix is too old: turned, and the step again
                predict(h);
                turnJacobian(h);
                turned = true;
                converged = solveStages(h, slowest);
            }
            if (!converged && !jacobianFresh_) {
                // the frozen matrix is too old: a new one, and the step again
                ++stats_.rejectedSteps;
                predict(h);
                refreshJacobian(h);
                turned = false;
                converged = solveStages(h, slowest);
            }
            if (!converged && stagePredicted(h)) {
                // a violent step (WI under gravity, its tip turning by 3 rad) where the stages'
                // quadratic misses: the continued polynomial, as on the other variants, for the
                // rest of this step, with a Jacobian at its middle stage
                ++stats_.rejectedSteps;
                extrapolateThisStep_ = true;
                predict(h);
                refreshJacobian(h);
                turned = false;
                converged = solveStages(h, slowest);
            }
            if (converged) {
                extrapolateThisStep_ = false;
                jacobianFresh_ = false;
                refreshNeeded_ = slowest > kRefreshRate;
                turnWasSlow_ = turned && slowest > method_.slowTurnRate;
                lastSlowest_ = slowest;
                break;
            }
            if (level_ == kMaxHalvings) fail(h);
            // Newton fails even with a fresh matrix: a shorter step, held (see above)
            if (grownNow_) holdLength_ = std::min(2 * holdLength_, kMaxHold);
            holdSteps_ = holdLength_;
            grownNow_ = false;
            ++level_;
            // the exact variant's Jacobian is taken at a step's predicted middle stage, which the
            // longer step's predictor may have missed by far (that is why it failed): a new one
            // at the shorter step's (the other variants take theirs at the step's start)
            if (turning_) refreshNeeded_ = true, turnWasSlow_ = true;
            ++stats_.rejectedSteps;
        }

        // time on the grid of the shortest steps, so that shorter steps add up to h exactly
        ticks_ += 1L << (kMaxHalvings - level_);
        t1_ = origin_ + static_cast<double>(ticks_) * std::ldexp(h_, -kMaxHalvings);
        if (grownNow_) holdLength_ = std::max(1, holdLength_ / 2);  // it grew back and held
        grownNow_ = false;
        if (holdSteps_ > 0) --holdSteps_;
        if (level_ > 0 && holdSteps_ == 0 && ticks_ % (1L << (kMaxHalvings - level_ + 1)) == 0) --level_, grownNow_ = true;
        lastStep_ = h;
        // the collocation polynomial at the step's end
        {
            const Eigen::Vector3d& e = method_.end;
            const Eigen::Vector3d slope = method_.slope / h, endA = h * method_.endA;
            const Pair e0 = Pair::Constant(e[0]), e1 = Pair::Constant(e[1]), e2 = Pair::Constant(e[2]);
            const Pair s0 = Pair::Constant(slope[0]), s1 = Pair::Constant(slope[1]), s2 = Pair::Constant(slope[2]);
            const Pair a0 = Pair::Constant(endA[0]), a1 = Pair::Constant(endA[1]), a2 = Pair::Constant(endA[2]);
            const Pair c = Pair::Constant(h * method_.endC);
            const double *zv0 = zv_.col(0).data(), *zv1 = zv_.col(1).data(), *zv2 = zv_.col(2).data();
            for (int d = 0; d < dofs_; d += 2) {
                const Pair Z0 = loadPair(zv0 + d), Z1 = loadPair(zv1 + d), Z2 = loadPair(zv2 + d), V0 = loadPair(v0_.data() + d);
                storePair(q1_.data() + d, loadPair(q0_.data() + d) + (a0 * Z0 + a1 * Z1 + a2 * Z2 + c * V0));
                storePair(v1_.data() + d, V0 + (Z0 * e0 + Z1 * e1 + Z2 * e2));
                storePair(a1_.data() + d, Z0 * s0 + Z1 * s1 + Z2 * s2);
            }
        }
        zvLast_.swap(zv_);
        predictorHistory_ = true;
        ++stats_.steps;
        stats_.lastStepSize = h;
        if (stats_.steps > options_.maxSteps)
            throw StepperFailure(std::string(method_.name) + ": the step budget solver.max_steps = " +
                                     std::to_string(options_.maxSteps) + " is used up",
                                 t1_);
    }

    // y(t) for t0 ≤ t ≤ t1 from (q, q̇, q̈) at both ends of the last step (quintic Hermite).
    void interpolate(double t, double* y) {
        if (stats_.steps == 0 || t >= t1_) {
            for (int i = 0; i < dofs_ / 6; ++i) {
                Eigen::Map<Eigen::Matrix<double, 6, 1>>(y + 12 * i) = q1_.segment<6>(6 * i);
                Eigen::Map<Eigen::Matrix<double, 6, 1>>(y + 12 * i + 6) = v1_.segment<6>(6 * i);
            }
            return;
        }
        const double h = t1_ - t0_, s = (t - t0_) / h;
        const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
        // basis of q0, h q̇0, h² q̈0, q1, h q̇1, h² q̈1, and its derivative in s
        const double p[6] = {1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5, s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5,
                             0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5),    10.0 * s3 - 15.0 * s4 + 6.0 * s5,
                             -4.0 * s3 + 7.0 * s4 - 3.0 * s5,          0.5 * (s3 - 2.0 * s4 + s5)};
        const double d[6] = {-30.0 * s2 + 60.0 * s3 - 30.0 * s4, 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4,
                             0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4), 30.0 * s2 - 60.0 * s3 + 30.0 * s4,
                             -12.0 * s2 + 28.0 * s3 - 15.0 * s4, 0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4)};
        const Pair pq0 = Pair::Constant(p[0]), pv0 = Pair::Constant(p[1] * h), pa0 = Pair::Constant(p[2] * h * h);
        const Pair pq1 = Pair::Constant(p[3]), pv1 = Pair::Constant(p[4] * h), pa1 = Pair::Constant(p[5] * h * h);
        const Pair dq0 = Pair::Constant(d[0] / h), dv0 = Pair::Constant(d[1]), da0 = Pair::Constant(d[2] * h);
        const Pair dq1 = Pair::Constant(d[3] / h), dv1 = Pair::Constant(d[4]), da1 = Pair::Constant(d[5] * h);
        // straight into y's interleaved order, coordinates d, d + 1 at a time
        for (int b = 0; b < dofs_ / 6; ++b)
            for (int j = 0; j < 6; j += 2) {
                const int at = 6 * b + j;
                const Pair Q0 = loadPair(q0_.data() + at), V0 = loadPair(v0_.data() + at), A0 = loadPair(a0_.data() + at);
                const Pair Q1 = loadPair(q1_.data() + at), V1 = loadPair(v1_.data() + at), A1 = loadPair(a1_.data() + at);
                storePair(y + 12 * b + j, pq0 * Q0 + pv0 * V0 + pa0 * A0 + pq1 * Q1 + pv1 * V1 + pa1 * A1);
                storePair(y + 12 * b + 6 + j, dq0 * Q0 + dv0 * V0 + da0 * A0 + dq1 * Q1 + dv1 * V1 + da1 * A1);
            }
    }

    [[noreturn]] void fail(double h) const {
        std::ostringstream msg;
        msg << method_.name << ": the Newton iteration did not converge in step " << stats_.steps + 1
            << " from t = " << t0_ << " s with dt = " << h_ << " s, even with a new Jacobian and steps down to "
            << h << " s; a smaller solver.dt (or looser Newton tolerances solver.rtol, solver.atol) may help";
        throw StepperFailure(msg.str(), t0_);
    }

    const CollocationMethod& method_;
    const Model& model_;
    SolverOptions options_;
    int dofs_;
    bool turning_;  // the exact variant: J − T kept in soft_, T added per step
    bool stagePrediction_;  // gauss6 on the exact variant: predict() from the stage velocities
    bool predictorHistory_ = false;  // zvLast_ and v1_ hold the last step's (not after a restart)
    bool extrapolateThisStep_ = false;  // the stage predictor failed in this step (step())
    double h_ = 0.0;
    double origin_ = 0.0;  // the step grid is origin + k h
    long ticks_ = 0;       // steps from the origin in units of h / 2^kMaxHalvings
    int level_ = 0;        // the current step is h / 2^level
    int holdSteps_ = 0;    // steps before a shortened step may grow back (step())
    int holdLength_ = 1;   // the hold after the next failure
    bool grownNow_ = false;  // the current level was entered by growing back
    double lastStep_ = 0.0, factoredStep_ = 0.0;
    double t0_ = 0.0, t1_ = 0.0;
    Eigen::VectorXd q0_, v0_, a0_, q1_, v1_, a1_;  // q, q̇, q̈ at both ends of the last step
    Eigen::VectorXd scaleQ_, scaleV_;              // inverse error weights of the corrections
    // per stage (columns): position and velocity increments, the last step's velocity
    // increments, W = (T⁻¹ ⊗ I) Z, accelerations, ΔW (of the real system, then the complex
    // one's real and imaginary parts) and work space
    Stages zq_, zv_, zvLast_, w_, dw_;
    Eigen::VectorXd state_, rate_;  // y and ẏ in the model's interleaved order
    Eigen::VectorXd stageStates_[3], stageRates_[3];  // the same at the three stages
    BlockJacobian jacobian_;
    AccelerationRows soft_;  // J − T's q̈ rows (exact_spring_tangent.hpp)
    NewtonSystem realSystem_;
    ComplexNewtonSystem complexSystem_;
    bool jacobianFresh_ = false, refreshNeeded_ = true;
    double lastSlowest_ = 1.0;
    bool turnWasSlow_ = false;
    bool turnedNow_ = false;  // the last turned matrix contracted slowly: the next refresh is full
    RunStats stats_;
};

}  // namespace

std::unique_ptr<Stepper> makeCollocationStepper(const Model& model, const SolverOptions& options,
                                                double outputInterval, const double* y0) {
    const CollocationMethod& method = options.method == Method::Radau5 ? radauIIA() : gaussLegendre();
    return std::make_unique<CollocationStepper>(method, model, options, outputInterval, y0);
}

}  // namespace rfem
