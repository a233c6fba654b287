// The static equilibrium (equilibrium_solve.hpp). The residual is the generalised force left
// unbalanced at rest, r(q) = M q̈(t0, q, q̇ = 0) of the model with its base frozen at t0: for the
// paper's variants r = Q − K q − Ω(q) exactly (B, C and F vanish with the base's rates), for the
// exact variant the same balance in its own coordinates. Its tangent is M ∂q̈/∂q from the
// model's Jacobian (analytic, or difference quotients for the exact variant), block
// tridiagonal: one sparse LU per iteration, O(n).
#include "equilibrium_solve.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cmath>
#include <limits>
#include <sstream>

#include "dense_spectrum.hpp"
#include "rfem/analysis.hpp"

namespace rfem {
namespace {

constexpr int kMaxEquilibriumIterations = 40;
constexpr double kSmallestLoadIncrement = 1.0 / 1024.0;

// The definition with every joint held at its value at t0 and the loads and gravity scaled by
// `share`: a base at rest in the pose of t0, under part of the loads.
ModelDefinition frozenAndScaled(const ModelDefinition& def, double t0, double share) {
    ModelDefinition d = def;
    for (DhJoint& joint : d.base.joints) {
        JointProfile held;
        held.kind = JointProfile::Kind::Constant;
        held.initial = evaluateProfile(joint.profile, t0).value;
        joint.profile = held;
    }
    d.gravity *= share;
    for (PointLoad& load : d.loads) load.force *= share, load.moment *= share;
    return d;
}

class Balance {
public:
    Balance(const Model& model, double t0) : model_(model), t0_(t0), n_(model.rfeCount()) {
        mass_ = massDiagonal(model);
        y_.assign(static_cast<size_t>(12 * n_), 0.0);
        ydot_.assign(y_.size(), 0.0);
    }

    // r(q) = M q̈ at rest, 6n
    Eigen::VectorXd residual(const Eigen::VectorXd& q, long& evaluations) {
        load(q);
        model_.stateDerivative(t0_, y_.data(), ydot_.data());
        ++evaluations;
        Eigen::VectorXd r(6 * n_);
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j < 6; ++j) r[6 * i + j] = mass_[6 * i + j] * ydot_[static_cast<size_t>(12 * i + 6 + j)];
        return r;
    }

    // ∂r/∂q = M ∂q̈/∂q, block tridiagonal
    Eigen::SparseMatrix<double> tangent(const Eigen::VectorXd& q, long& evaluations) {
        load(q);
        model_.stateJacobian(t0_, y_.data(), blocks_);
        ++evaluations;
        std::vector<Eigen::Triplet<double>> entries;
        entries.reserve(static_cast<size_t>(108 * n_));
        for (int i = 0; i < n_; ++i)
            for (int b = -1; b <= 1; ++b) {
                const int k = i + b;
                if (k < 0 || k >= n_) continue;
                const Eigen::Matrix<double, 12, 12>& block =
                    b < 0 ? blocks_.lower[static_cast<size_t>(i)]
                          : (b == 0 ? blocks_.diag[static_cast<size_t>(i)] : blocks_.upper[static_cast<size_t>(i)]);
                for (int r = 0; r < 6; ++r)
                    for (int c = 0; c < 6; ++c)
                        if (block(6 + r, c) != 0.0)
                            entries.emplace_back(6 * i + r, 6 * k + c, mass_[6 * i + r] * block(6 + r, c));
            }
        Eigen::SparseMatrix<double> J(6 * n_, 6 * n_);
        J.setFromTriplets(entries.begin(), entries.end());
        return J;
    }

    const Eigen::VectorXd& mass() const { return mass_; }

private:
    void load(const Eigen::VectorXd& q) {
        for (int i = 0; i < n_; ++i)
            for (int j = 0; j < 6; ++j) {
                y_[static_cast<size_t>(12 * i + j)] = q[6 * i + j];
                y_[static_cast<size_t>(12 * i + 6 + j)] = 0.0;
            }
    }

    const Model& model_;
    double t0_;
    int n_;
    Eigen::VectorXd mass_;
    std::vector<double> y_, ydot_;
    BlockJacobian blocks_;
};

double tipDistance(const Model& model, const Eigen::VectorXd& q) {
    const TipDisplacement tip = model.tipDisplacement(q.data());
    return std::hypot(tip.U2, tip.U3, tip.U);
}

// Newton on r(q) = 0 from q (updated in place when it converges). Returns "" or why it failed.
std::string newton(const Model& model, double t0, const SolverOptions& options, double limit, Eigen::VectorXd& q,
                   Equilibrium& out) {
    Balance balance(model, t0);
    Eigen::VectorXd x = q;
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    for (int iteration = 1; iteration <= kMaxEquilibriumIterations; ++iteration) {
        const Eigen::VectorXd r = balance.residual(x, out.residualEvaluations);
        if (!r.allFinite()) return "the unbalanced forces are no longer finite";
        const Eigen::SparseMatrix<double> J = balance.tangent(x, out.jacobianEvaluations);
        lu.compute(J);
        if (lu.info() != Eigen::Success) return "the tangent stiffness is singular";
        const Eigen::VectorXd dx = lu.solve(-r);
        ++out.iterations;
        if (!dx.allFinite()) return "the Newton correction is not finite (a singular tangent stiffness)";
        x += dx;
        if (!(tipDistance(model, x) <= limit))
            return "the tip left the model's range (more than " + std::to_string(limit) + " m from its place)";
        bool small = true;
        for (int k = 0; k < x.size(); ++k) small = small && std::abs(dx[k]) <= options.atol + options.rtol * std::abs(x[k]);
        if (small) {
            q = x;
            return "";
        }
    }
    return "Newton did not converge in " + std::to_string(kMaxEquilibriumIterations) + " iterations";
}

// The smallest real part of eig(M⁻¹ K_T), K_T = −∂r/∂q: negative means the equilibrium is unstable.
double lowestSquaredFrequency(const Model& model, double t0, const Eigen::VectorXd& q, long& evaluations) {
    Balance balance(model, t0);
    const Eigen::MatrixXd J(balance.tangent(q, evaluations));
    const Eigen::VectorXd invM = balance.mass().cwiseInverse();
    const Eigen::MatrixXd A = -(invM.asDiagonal() * J);
    Eigen::VectorXcd values;
    if (!generalEigenvalues(A, values)) return std::numeric_limits<double>::quiet_NaN();
    return values.real().minCoeff();
}

std::string fraction(double share) {
    std::ostringstream s;
    s.precision(4);
    s << share;
    return s.str();
}

}  // namespace

Equilibrium solveEquilibrium(const Model& model, const SolverOptions& options, double t0) {
    Equilibrium out;
    const int dofs = model.dofs();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(dofs);
    if (dofs == 0) {
        out.converged = true;
        out.loadFactor = 1.0;
        return out;
    }
    const ModelDefinition& def = model.definition();
    const double defaultLimit = (model.variant() == Variant::Exact ? 3.0 : 1.0) * model.division().length;
    const double limit = options.divergenceLimit > 0.0 ? options.divergenceLimit : defaultLimit;
    const bool linear = model.variant() == Variant::StaticLinear || model.variant() == Variant::Linear;

    // the linear variants in one increment (Newton converges in one correction, the second
    // confirms it); the others in increments that halve on failure and double on success
    double share = 0.0, increment = 1.0;
    std::string why;
    while (share < 1.0) {
        const double target = std::min(1.0, share + increment);
        const Model stepModel(frozenAndScaled(def, t0, target));
        why = newton(stepModel, t0, options, limit, q, out);
        if (why.empty()) {
            share = target;
            ++out.loadSteps;
            increment = std::min(1.0, 2.0 * increment);
            continue;
        }
        ++out.rejectedSteps;
        increment *= 0.5;
        if (linear || increment < kSmallestLoadIncrement) break;
    }
    out.loadFactor = share;
    out.q.assign(q.data(), q.data() + dofs);
    const Model full(frozenAndScaled(def, t0, 1.0));
    {
        Balance balance(full, t0);
        const Eigen::VectorXd r = balance.residual(q, out.residualEvaluations);
        out.residual = r.cwiseAbs().maxCoeff();
        out.loadScale = balance.residual(Eigen::VectorXd::Zero(dofs), out.residualEvaluations).cwiseAbs().maxCoeff();
    }
    if (share < 1.0) {
        std::ostringstream msg;
        msg << "no static equilibrium found: Newton with load stepping carried " << fraction(share)
            << " of the loads and gravity, and no increment beyond it converged (down to 1/1024 of the loads: " << why
            << "). The loads are likely beyond a limit point of the model (the largest it can carry), or the link "
               "buckles; lower the loads, or try model.variant = \"exact\" for large deflections";
        out.cause = FailureCause::SolverFailure;
        out.message = msg.str();
        return out;
    }
    if (model.rfeCount() <= kMaxStabilityCheckRfes) {
        out.stabilityChecked = true;
        out.lowestSquaredFrequency = lowestSquaredFrequency(full, t0, q, out.jacobianEvaluations);
        const double scale = std::abs(lowestSquaredFrequency(full, t0, Eigen::VectorXd::Zero(dofs), out.jacobianEvaluations));
        if (out.lowestSquaredFrequency < -1e-9 * scale) {
            std::ostringstream msg;
            msg << "the equilibrium found is unstable: the tangent stiffness there has a negative eigenvalue (ω² = "
                << out.lowestSquaredFrequency << " 1/s² in M⁻¹K_T): the link buckles under these loads (a "
                << "compressive load above its critical load), and no stable equilibrium lies on the path from the "
                   "undeformed state";
            out.cause = FailureCause::PhysicalInstability;
            out.message = msg.str();
            return out;
        }
    }
    out.converged = true;
    return out;
}

namespace {

// Holds the equilibrium at the start time (solved on the first advance) for every later time.
class StaticStepper final : public Stepper {
public:
    StaticStepper(const Model& model, const SolverOptions& options) : model_(model), options_(options) {}

    void advanceTo(double, double* y) override {
        if (!solved_) {
            const Equilibrium e = solveEquilibrium(model_, options_, start_);
            stats_.steps += e.loadSteps;
            stats_.rejectedSteps += e.rejectedSteps;
            stats_.newtonIterations += e.iterations;
            stats_.rhsEvaluations += e.residualEvaluations;
            stats_.jacobianEvaluations += e.jacobianEvaluations;
            stats_.equilibriumResidual = e.residual;
            if (!e.converged) throw StepperFailure(e.message, start_);
            q_ = e.q;
            solved_ = true;
        }
        for (int i = 0; i < model_.rfeCount(); ++i)
            for (int j = 0; j < 6; ++j) {
                y[12 * i + j] = q_[static_cast<size_t>(6 * i + j)];
                y[12 * i + 6 + j] = 0.0;
            }
    }

    RunStats stats() const override { return stats_; }

    // a new start: the equilibrium with the base frozen there
    void restartFrom(double t, const double*) override {
        start_ = t;
        solved_ = false;
    }

private:
    const Model& model_;
    SolverOptions options_;
    double start_ = 0.0;
    bool solved_ = false;
    std::vector<double> q_;
    RunStats stats_;
};

}  // namespace

std::unique_ptr<Stepper> makeStaticStepper(const Model& model, const SolverOptions& options) {
    return std::make_unique<StaticStepper>(model, options);
}

}  // namespace rfem
