// Implicit three-stage collocation methods on a fixed step that may span many output
// intervals, for links whose response is carried by their low modes while the stiff axial and
// shear modes (ω_max h ≫ 1) are barely excited:
//   gauss6  Gauss–Legendre: order 6, A-stable and symmetric: no numerical damping at any
//           frequency, quadratic invariants (the energy of a linear undamped link) conserved;
//   radau5  Radau IIA: order 5, L-stable, stiffly accurate: damps what it cannot resolve.
//
// Stages Y_i = y0 + Z_i at t0 + c_i h solve Z = h (A ⊗ I) F(Z), by simplified Newton with a
// frozen Jacobian J of Model::stateJacobian, as in Hairer & Wanner's RADAU5 (Solving ODEs II,
// IV.8): with T⁻¹A⁻¹T = Λ = [[γ, 0, 0], [0, α, β], [0, −β, α]] and W = (T⁻¹ ⊗ I) Z, the 3 × 12n
// stage system splits into I − (h/γ) J (real γ) and I − (h/μ) J with μ = α − iβ, both solved
// by the block-tridiagonal solver (newton_system.hpp). The factorisations are kept over many
// steps and refreshed only when the iteration slows down. Each step's stages are predicted by
// extrapolating the collocation polynomial of the previous step.
//
// Outputs between steps come from the quintic Hermite interpolant of (q, q̇, q̈) at both ends of
// the step: O(h⁶), below the error of the nodes, whereas the collocation polynomial itself is
// only O(h⁴) between them. The end accelerations cost nothing for radau5 (its last node is the
// step's end) and one evaluation of the right-hand side per step for gauss6.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <sstream>
#include <vector>

#include "newton_system.hpp"
#include "stepper.hpp"

namespace rfem {
namespace {

constexpr int kMaxNewtonIterations = 7;
constexpr double kDivergingRate = 0.9;  // contraction per iteration taken as divergence
constexpr double kRestartRate = 0.5;    // slower than this within a step: new J, step again
constexpr double kRefreshRate = 0.1;    // a step contracting slower refreshes J for the next

// A three-stage collocation method: its nodes c and matrix A, the transformation of A⁻¹ and the
// predictor of the next stages.
struct CollocationMethod {
    const char* name = "";
    double c[3] = {};
    Eigen::Matrix3d A, Ainv, T, Tinv;
    double gamma = 0.0, alpha = 0.0, beta = 0.0;  // eigenvalues γ and α ± iβ of A⁻¹
    Eigen::Matrix3d lambda;                       // Λ = T⁻¹A⁻¹T
    Eigen::Vector3d end;                          // y1 = y0 + Σ end_j Z_j (the polynomial at s = 1)
    Eigen::Matrix3d predictor;                    // next step's Z_i ≈ Σ_j predictor_ij Z_j
    bool endIsNode = false;                       // c_3 = 1: f(y1) = F_3 (stiffly accurate)

    CollocationMethod(const char* methodName, const double (&nodes)[3], const Eigen::Matrix3d& matrix)
        : name(methodName), A(matrix) {
        for (int i = 0; i < 3; ++i) c[i] = nodes[i];
        Ainv = A.inverse();
        // A⁻¹ w = (α + iβ) w, w = a + ib, gives A⁻¹a = αa − βb and A⁻¹b = βa + αb: with
        // T = [v, a, b] (v the real eigenvector), A⁻¹T = TΛ as in the header comment
        const Eigen::EigenSolver<Eigen::Matrix3d> es(Ainv);
        int real = 0, upper = 0;
        for (int k = 0; k < 3; ++k) {
            if (std::abs(es.eigenvalues()[k].imag()) < 1e-12)
                real = k;
            else if (es.eigenvalues()[k].imag() > 0.0)
                upper = k;
        }
        gamma = es.eigenvalues()[real].real();
        alpha = es.eigenvalues()[upper].real();
        beta = es.eigenvalues()[upper].imag();
        T.col(0) = es.eigenvectors().col(real).real();
        T.col(1) = es.eigenvectors().col(upper).real();
        T.col(2) = es.eigenvectors().col(upper).imag();
        Tinv = T.inverse();
        lambda << gamma, 0.0, 0.0, 0.0, alpha, beta, 0.0, -beta, alpha;
        // the collocation polynomial of a step, u(s) = y0 + Σ_j L_j(s) Z_j on the nodes {0, c_j}
        auto lagrange = [&](int j, double s) {
            double value = s / c[j];
            for (int k = 0; k < 3; ++k)
                if (k != j) value *= (s - c[k]) / (c[j] - c[k]);
            return value;
        };
        for (int j = 0; j < 3; ++j) end[j] = lagrange(j, 1.0);
        endIsNode = c[2] == 1.0;
        // continued to the next step: Z_i ≈ u(1 + c_i) − u(1)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) predictor(i, j) = lagrange(j, 1.0 + c[i]) - end[j];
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
        return CollocationMethod("radau5", {(4.0 - r) / 10.0, (4.0 + r) / 10.0, 1.0}, A);
    }();
    return method;
}

class CollocationStepper final : public Stepper {
public:
    CollocationStepper(const CollocationMethod& method, const Model& model, const SolverOptions& options,
                       double outputInterval, const double* y0)
        : method_(method), model_(model), options_(options), size_(model.stateSize()) {
        // steps of about solver.dt that land on every output time (dt ≤ output interval) or on
        // every m-th one (dt ≈ m × output interval)
        if (options.dt >= outputInterval)
            h_ = outputInterval * std::max(1.0, std::round(options.dt / outputInterval));
        else
            h_ = outputInterval / std::ceil(outputInterval / options.dt - 1e-9);
        y0_ = Eigen::Map<const Eigen::VectorXd>(y0, size_);
        y1_ = y0_;
        for (auto* v : {&f0_, &f1_, &stage_, &scale_}) v->setZero(size_);
        for (auto* m : {&z_, &zLast_, &w_, &dw_, &f_, &r_}) m->setZero(size_, 3);
        derivative(0.0, y1_.data(), f1_.data());
    }

    void advanceTo(double tout, double* y) override {
        while (t1_ < tout - 1e-12 * std::max(1.0, std::abs(tout))) step();
        interpolate(tout, y);
    }

    RunStats stats() const override { return stats_; }

    void restartFrom(double t, const double* y) override {
        // a new step grid from t (the last step may have run past it), no predictor history,
        // and a new Jacobian: the coordinates changed
        origin_ = t1_ = t;
        stepsFromOrigin_ = 0;
        y1_ = Eigen::Map<const Eigen::VectorXd>(y, size_);
        derivative(t, y1_.data(), f1_.data());
        zLast_.setZero();
        refreshNeeded_ = true;
    }

private:
    void derivative(double t, const double* y, double* ydot) {
        model_.stateDerivative(t, y, ydot);
        ++stats_.rhsEvaluations;
    }

    void refreshJacobian() {
        model_.stateJacobian(t0_, y0_.data(), jacobian_);
        ++stats_.jacobianEvaluations;
        realSystem_.factorFirstOrder(jacobian_, h_ / method_.gamma);
        complexSystem_.factorFirstOrder(jacobian_, h_ / std::complex<double>(method_.alpha, -method_.beta));
        jacobianFresh_ = true;
    }

    void predictStages() {
        z_.noalias() = zLast_.lazyProduct(method_.predictor.transpose());
    }

    // Simplified Newton on the stage equations from the predicted Z; false if it diverges or
    // stalls. `slowest` is the slowest contraction seen.
    bool solveStages(double& slowest) {
        const CollocationMethod& m = method_;
        const double h = h_;
        // stages are the columns of n × 3 matrices: (T⁻¹ ⊗ I) Z is Z T⁻ᵀ
        w_.noalias() = z_.lazyProduct(m.Tinv.transpose());
        const Eigen::Matrix3d lambda = m.lambda.transpose() / h;
        const double cReal = h / m.gamma;
        const std::complex<double> cComplex = h / std::complex<double>(m.alpha, -m.beta);
        const double cr = cComplex.real(), ci = cComplex.imag();
        double previous = 0.0;
        slowest = 0.0;
        for (int it = 0; it < kMaxNewtonIterations; ++it) {
            for (int i = 0; i < 3; ++i) {
                stage_ = y0_ + z_.col(i);
                model_.stateDerivative(t0_ + m.c[i] * h, stage_.data(), f_.col(i).data());
            }
            stats_.rhsEvaluations += 3;
            ++stats_.newtonIterations;
            // right-hand sides of the transformed system, (T⁻¹ ⊗ I) F − (Λ/h) W, times h/γ and h/μ
            r_.noalias() = f_.lazyProduct(m.Tinv.transpose());
            r_.noalias() -= w_.lazyProduct(lambda);
            dw_.col(0) = cReal * r_.col(0);
            dw_.col(1) = cr * r_.col(1) - ci * r_.col(2);
            dw_.col(2) = cr * r_.col(2) + ci * r_.col(1);
            realSystem_.solveFirstOrder(dw_.col(0).data());
            complexSystem_.solveFirstOrder(dw_.col(1).data(), dw_.col(2).data());
            // W += ΔW, Z += ΔZ = (T ⊗ I) ΔW; the norm of ΔZ in units of the tolerances
            w_ += dw_;
            r_.noalias() = dw_.lazyProduct(m.T.transpose());
            z_ += r_;
            const double norm = (r_.cwiseAbs().array().colwise() * scale_.array()).maxCoeff();
            if (!std::isfinite(norm)) return false;
            // converged when the next correction, by the observed contraction, is within the
            // tolerances; at the first iteration, with no rate yet, when this correction is
            if (it == 0) {
                if (norm <= 1.0) return true;
            } else {
                const double rate = norm / previous;
                slowest = std::max(slowest, rate);
                if (rate >= kDivergingRate) return false;
                if (rate / (1.0 - rate) * norm <= 1.0) return true;
                if (rate > kRestartRate) return false;
            }
            previous = norm;
        }
        return false;
    }

    void step() {
        // the new step starts where the last one ended
        t0_ = t1_;
        y0_.swap(y1_);
        f0_.swap(f1_);
        // inverse error weights; a velocity correction counts as the displacement it makes in a
        // step (an overestimate for the stiff modes, whose amplitude it changes by Δv/ω ≪ hΔv)
        for (int k = 0; k < size_; ++k) {
            const double unit = (k % 12) < 6 ? 1.0 : h_;
            scale_[k] = unit / (options_.atol + options_.rtol * unit * std::abs(y0_[k]));
        }
        if (stats_.steps == 0 || refreshNeeded_) refreshJacobian();
        predictStages();
        double slowest = 0.0;
        bool converged = solveStages(slowest);
        if (!converged && !jacobianFresh_) {
            // the frozen matrix is too old: a new one at (t0, y0), and the step again
            ++stats_.rejectedSteps;
            refreshJacobian();
            predictStages();
            converged = solveStages(slowest);
        }
        if (!converged) fail();
        jacobianFresh_ = false;
        refreshNeeded_ = slowest > kRefreshRate;

        ++stepsFromOrigin_;
        t1_ = origin_ + static_cast<double>(stepsFromOrigin_) * h_;
        y1_.noalias() = y0_ + z_ * method_.end;
        if (method_.endIsNode) {
            // f(y1) = F_3 = ((A⁻¹ ⊗ I) Z)_3 / h, consistent with the converged stages
            f1_.noalias() = z_ * (method_.Ainv.row(2).transpose() / h_);
        } else {
            derivative(t1_, y1_.data(), f1_.data());
        }
        zLast_.swap(z_);
        ++stats_.steps;
        stats_.lastStepSize = h_;
        if (stats_.steps > options_.maxSteps)
            throw StepperFailure(std::string(method_.name) + ": the step budget solver.max_steps = " +
                                     std::to_string(options_.maxSteps) + " is used up",
                                 t1_);
    }

    // y(t) for t0 ≤ t ≤ t1 from (q, q̇, q̈) at both ends of the last step (quintic Hermite).
    void interpolate(double t, double* y) const {
        if (stats_.steps == 0 || t >= t1_) {
            Eigen::Map<Eigen::VectorXd>(y, size_) = y1_;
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
        for (int i = 0; i < size_ / 12; ++i)
            for (int j = 0; j < 6; ++j) {
                const int q = 12 * i + j, v = q + 6;
                const double a[6] = {y0_[q], h * y0_[v], h * h * f0_[v], y1_[q], h * y1_[v], h * h * f1_[v]};
                double position = 0.0, rate = 0.0;
                for (int b = 0; b < 6; ++b) position += p[b] * a[b], rate += d[b] * a[b];
                y[q] = position;
                y[v] = rate / h;
            }
    }

    [[noreturn]] void fail() const {
        std::ostringstream msg;
        msg << method_.name << ": the Newton iteration did not converge in step " << stats_.steps + 1
            << " from t = " << t0_ << " s with dt = " << h_
            << " s, even with a new Jacobian; a smaller solver.dt may help";
        throw StepperFailure(msg.str(), t0_);
    }

    const CollocationMethod& method_;
    const Model& model_;
    SolverOptions options_;
    int size_;
    double h_ = 0.0;
    double origin_ = 0.0;      // the step grid is origin + k h
    long stepsFromOrigin_ = 0;
    double t0_ = 0.0, t1_ = 0.0;
    Eigen::VectorXd y0_, y1_, f0_, f1_;  // y and ẏ at both ends of the last step
    Eigen::VectorXd stage_, scale_;      // a stage state; inverse error weights
    // per stage (columns): increments Z, the last step's Z, W = (T⁻¹ ⊗ I) Z, F(Z), ΔW (of the
    // real system, then the complex one's real and imaginary parts), and work space
    Eigen::Matrix<double, Eigen::Dynamic, 3> z_, zLast_, w_, f_, dw_, r_;
    BlockJacobian jacobian_;
    NewtonSystem realSystem_;
    ComplexNewtonSystem complexSystem_;
    bool jacobianFresh_ = false, refreshNeeded_ = false;
    RunStats stats_;
};

}  // namespace

std::unique_ptr<Stepper> makeCollocationStepper(const Model& model, const SolverOptions& options,
                                                double outputInterval, const double* y0) {
    const CollocationMethod& method = options.method == "radau5" ? radauIIA() : gaussLegendre();
    return std::make_unique<CollocationStepper>(method, model, options, outputInterval, y0);
}

}  // namespace rfem
