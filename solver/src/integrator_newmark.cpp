// Newmark's average-acceleration method (β = 1/4, γ = 1/2: the trapezoidal rule, A-stable,
// energy-conserving on linear undamped systems) with Newton iteration on the nonlinear
// residual and a fixed step; with solver.hht_alpha = α ∈ [−1/3, 0) it is HHT-α, which damps
// the highest frequencies (β = (1 − α)²/4, γ = 1/2 − α) and stays second order.
//
// In the unknown q̈_{n+1} = a, the residual scaled by M⁻¹ is
//   ρ(a) = a − (1 + α) f(t_{n+1}, q_{n+1}(a), q̇_{n+1}(a)) + α f(t_n, q_n, q̇_n),
// f = M⁻¹(Q − …) the accelerations of Model::stateDerivative; ∂ρ/∂a = I − c1 D − c2 A with
// c1 = (1 + α)γh, c2 = (1 + α)βh² (newton_system.hpp).
#include <cmath>
#include <sstream>
#include <vector>

#include "newton_system.hpp"
#include "stepper.hpp"

namespace rfem {
namespace {

constexpr int kMaxNewmarkIterations = 12;
constexpr int kJacobianAge = 50;  // steps before the iteration matrix is refreshed anyway
constexpr int kMaxRefreshes = 3;  // new matrices within one step when Newton is slow

class NewmarkStepper final : public Stepper {
public:
    NewmarkStepper(const Model& model, const SolverOptions& options, double outputInterval, const double* y0)
        : model_(model), options_(options), dofs_(model.dofs()) {
        const double substeps = std::ceil(outputInterval / options.dt - 1e-9);
        h_ = outputInterval / std::max(1.0, substeps);
        alpha_ = options.hhtAlpha;
        beta_ = 0.25 * (1.0 - alpha_) * (1.0 - alpha_);
        gamma_ = 0.5 - alpha_;
        for (auto* v : {&q_, &v_, &a_, &fOld_, &q1_, &v1_, &a1_, &rho_}) v->assign(dofs_, 0.0);
        y_.assign(2 * dofs_, 0.0);
        ydot_.assign(2 * dofs_, 0.0);
        split(y0, q_.data(), v_.data());
        accelerations(0.0, q_.data(), v_.data(), a_.data());
        fOld_ = a_;
    }

    void advanceTo(double tout, double* y) override {
        const double t0 = t_;
        const long m = stepsAcross(t0, tout, h_);
        const double h = (tout - t0) / static_cast<double>(m);
        for (long k = 0; k < m; ++k) step(t0 + static_cast<double>(k) * h, h);
        t_ = tout;
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) {
                y[12 * i + j] = q_[6 * i + j];
                y[12 * i + 6 + j] = v_[6 * i + j];
            }
    }

    RunStats stats() const override { return stats_; }

    void restartFrom(double t, const double* y) override {
        split(y, q_.data(), v_.data());
        accelerations(t, q_.data(), v_.data(), a_.data());
        fOld_ = a_;
        factoredStep_ = 0.0;  // the iteration matrix belongs to the old coordinates
    }

private:
    void split(const double* y, double* q, double* v) const {
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) {
                q[6 * i + j] = y[12 * i + j];
                v[6 * i + j] = y[12 * i + 6 + j];
            }
    }

    void interleave(const double* q, const double* v) {
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) {
                y_[12 * i + j] = q[6 * i + j];
                y_[12 * i + 6 + j] = v[6 * i + j];
            }
    }

    void accelerations(double t, const double* q, const double* v, double* f) {
        interleave(q, v);
        model_.stateDerivative(t, y_.data(), ydot_.data());
        ++stats_.rhsEvaluations;
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) f[6 * i + j] = ydot_[12 * i + 6 + j];
    }

    void refreshIterationMatrix(double t, double h) {
        interleave(q1_.data(), v1_.data());
        model_.stateJacobian(t, y_.data(), jacobian_);
        newton_.factor(jacobian_, (1.0 + alpha_) * gamma_ * h, (1.0 + alpha_) * beta_ * h * h);
        ++stats_.jacobianEvaluations;
        jacobianStep_ = stats_.steps;
        factoredStep_ = h;
    }

    void predict(double h) {
        for (int k = 0; k < dofs_; ++k) {
            q1_[k] = q_[k] + h * v_[k] + h * h * ((0.5 - beta_) * a_[k] + beta_ * a1_[k]);
            v1_[k] = v_[k] + h * ((1.0 - gamma_) * a_[k] + gamma_ * a1_[k]);
        }
    }

    void step(double t, double h) {
        a1_ = a_;  // predictor: constant acceleration
        predict(h);
        // iterations done with the current matrix in this step; "many" if it is from an earlier step
        int itersOnMatrix = 1000, refreshes = 0;
        if (stats_.steps == 0 || stats_.steps - jacobianStep_ >= kJacobianAge ||
            std::abs(h - factoredStep_) > 1e-9 * h) {  // h varies by rounding between output intervals
            refreshIterationMatrix(t + h, h);
            itersOnMatrix = 0;
        }
        double previous = INFINITY;
        for (int it = 0;; ++it) {
            accelerations(t + h, q1_.data(), v1_.data(), rho_.data());
            for (int k = 0; k < dofs_; ++k) rho_[k] = -(a1_[k] - (1.0 + alpha_) * rho_[k] + alpha_ * fOld_[k]);
            newton_.solveReduced(rho_.data());  // δa
            ++stats_.newtonIterations;
            // converged when the displacement correction βh²δa is below the tolerances
            double norm = 0.0;
            for (int k = 0; k < dofs_; ++k) {
                a1_[k] += rho_[k];
                const double dq = beta_ * h * h * rho_[k];
                norm = std::max(norm, std::abs(dq) / (options_.atol + options_.rtol * std::abs(q1_[k])));
            }
            predict(h);
            ++itersOnMatrix;
            if (!std::isfinite(norm)) fail(t, "the Newton iteration produced non-finite values");
            if (norm <= 1.0) break;
            // modified Newton stalled or slow (a stale matrix, or one of a predictor far from
            // the solution, as in violent large-rotation steps): a new matrix at this iterate
            const bool slow = it > 0 && norm > 0.5 * previous;
            const bool late = it + 1 >= kMaxNewmarkIterations / 2;
            if ((slow || late) && itersOnMatrix >= 2 && refreshes < kMaxRefreshes) {
                refreshIterationMatrix(t + h, h);
                itersOnMatrix = 0;
                ++refreshes;
            } else if (it + 1 >= kMaxNewmarkIterations) {
                std::ostringstream why;
                why << "the Newton iteration did not converge in " << kMaxNewmarkIterations
                    << " iterations (last correction " << norm << " × tolerance)";
                fail(t, why.str());
            }
            previous = norm;
        }
        q_.swap(q1_);
        v_.swap(v1_);
        a_ = a1_;
        if (alpha_ != 0.0) accelerations(t + h, q_.data(), v_.data(), fOld_.data());  // f_n at the converged state
        ++stats_.steps;
        stats_.lastStepSize = h;
        if (stats_.steps > maxSteps_)
            throw StepperFailure("the step budget solver.max_steps = " + std::to_string(maxSteps_) + " is used up", t_);
    }

    [[noreturn]] void fail(double t, const std::string& why) {
        std::ostringstream msg;
        msg << "newmark: " << why << " in the step from t = " << t << " s with dt = " << h_
            << " s; a smaller solver.dt or a damping hht_alpha may help";
        throw StepperFailure(msg.str(), t);
    }

    const Model& model_;
    SolverOptions options_;
    int dofs_;
    double h_ = 0.0, t_ = 0.0, alpha_ = 0.0, beta_ = 0.25, gamma_ = 0.5;
    std::vector<double> q_, v_, a_, fOld_, q1_, v1_, a1_, rho_, y_, ydot_;
    BlockJacobian jacobian_;
    NewtonSystem newton_;
    long jacobianStep_ = 0;
    double factoredStep_ = 0.0;
    RunStats stats_;
    long maxSteps_ = options_.maxSteps;
};

}  // namespace

std::unique_ptr<Stepper> makeNewmarkStepper(const Model& model, const SolverOptions& options,
                                            double outputInterval, const double* y0) {
    return std::make_unique<NewmarkStepper>(model, options, outputInterval, y0);
}

}  // namespace rfem
