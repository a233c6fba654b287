// The modal method (named by the paper as an alternative): q = Φ η + Ψ ζ on the eigenvectors
// of (M, K) at the undeformed state, mass-normalised, Φ the first m (integrated) and Ψ the rest
// (held quasi-static). The integrated equations η̈ = Φᵀ M q̈(t, q, Φη̇) keep every term of (38)
// — B, C, F and Ω evaluated on the reconstructed q — and are integrated by DOPRI5 with
// solver.rtol/atol. The dropped modes are not dropped from q: at every right-hand side ζ solves
// Ψᵀ M q̈(t, Φη + Ψζ, Φη̇) = 0, their static response (ζ̈ and ζ̇ neglected) to the forces of
// the moment. That keeps the stiffening of a spinning link: the centrifugal force stretches the
// link through its stiff axial modes, and that tension (through Ω) stiffens the bending modes
// kept; with Ψζ left out, 6 or 12 modes kept the centrifugal softening C but lost the tension,
// and diverged on WII. The stiff modes still do not limit DOPRI5's step (they have no dynamics
// here); the error left is that of treating modes above ω_m quasi-statically, which falls as
// m grows. `rfem run` reports it and `rfem bench` charts it against the full model.
#include <Eigen/Dense>
#include <sstream>

#include "rfem/analysis.hpp"
#include "stepper.hpp"

namespace rfem {
namespace {

constexpr int kMaxModalDofs = 6 * kMaxDenseModesRfes;

class ModalStepper final : public Stepper {
public:
    ModalStepper(const Model& model, const SolverOptions& options, double outputInterval, const double* y0)
        : model_(model), dofs_(model.dofs()) {
        if (dofs_ > kMaxModalDofs) {
            std::ostringstream msg;
            msg << "modal: n = " << model.rfeCount() << " is too large for the dense eigen-decomposition (n ≤ "
                << kMaxModalDofs / 6 << ")";
            throw StepperFailure(msg.str(), 0.0);
        }
        m_ = std::min(options.modes, dofs_);
        if (m_ < 1) throw StepperFailure("modal: solver.modes must be ≥ 1", 0.0);
        if (model.variant() == Variant::Exact)
            throw StepperFailure("modal: the modes are those of the small-deflection model; the exact variant needs "
                                 "another method (" + methodNamesOtherThan(Method::Modal) + ")", 0.0);
        buildBasis();
        const std::vector<double> z0 = project(y0);
        warmStart(y0);
        y_.resize(2 * static_cast<size_t>(dofs_));
        ydot_.resize(y_.size());
        z_ = z0;
        inner_ = makeDopri5Stepper([this](double t, const double* z, double* zdot) { reducedRhs(t, z, zdot); },
                                   z0.size(), options, outputInterval, z0.data());
        z_ = z0;
    }

    void advanceTo(double tout, double* y) override {
        // the Newton matrix is refreshed only when the iteration slows (the base's rates and the
        // tension change slowly; a refresh costs a Jacobian and a dense factorisation)
        if (slowIterations_) refreshIteration(tout);
        slowIterations_ = false;
        inner_->advanceTo(tout, z_.data());
        reconstruct(z_.data(), y);
    }

    RunStats stats() const override { return inner_->stats(); }

    void restartFrom(double t, const double* y) override {
        z_ = project(y);
        warmStart(y);
        inner_->restartFrom(t, z_.data());
    }

private:
    // modal coordinates of a state by mass-weighted projection: η = Φᵀ M q, η̇ = Φᵀ M q̇
    std::vector<double> project(const double* y) const {
        std::vector<double> z(2 * static_cast<size_t>(m_));
        Eigen::VectorXd q(dofs_), v(dofs_);
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) q[6 * i + j] = y[12 * i + j], v[6 * i + j] = y[12 * i + 6 + j];
        Eigen::Map<Eigen::VectorXd>(z.data(), m_) = phiTM_ * q;
        Eigen::Map<Eigen::VectorXd>(z.data() + m_, m_) = phiTM_ * v;
        return z;
    }

    void buildBasis() {
        const NaturalModes modes = naturalModes(model_, dofs_);
        const Eigen::VectorXd M = massDiagonal(model_);
        phi_ = modes.shapes.leftCols(m_);  // ΦᵀMΦ = I
        phiTM_ = phi_.transpose() * M.asDiagonal();
        const int rest = dofs_ - m_;
        psi_ = modes.shapes.rightCols(rest);  // ΨᵀMΨ = I, ΦᵀMΨ = 0
        psiTM_ = psi_.transpose() * M.asDiagonal();
        // the iteration matrix until the first refresh: −Ψᵀ K Ψ = −diag(ω²)
        const Eigen::VectorXd negativeSquares = -modes.omega.tail(rest).cwiseAbs2();
        iteration_.compute(Eigen::MatrixXd(negativeSquares.asDiagonal()));
        zeta_ = Eigen::VectorXd::Zero(rest);
    }

    // the quasi-static part of a state: its components on Ψ
    void warmStart(const double* y) {
        if (psi_.cols() == 0) return;
        Eigen::VectorXd q(dofs_);
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) q[6 * i + j] = y[12 * i + j];
        zeta_ = psiTM_ * q;
    }

    // ∂(Ψᵀ M q̈)/∂ζ = Ψᵀ M (∂q̈/∂q) Ψ at the current state, the quasi-static solve's Newton
    // matrix for the next output interval (the base's rates and the tension change slowly)
    void refreshIteration(double t) {
        if (psi_.cols() == 0) return;
        reconstruct(z_.data(), y_.data());
        model_.stateJacobian(t, y_.data(), jacobian_);
        Eigen::MatrixXd Jqq = Eigen::MatrixXd::Zero(dofs_, dofs_);
        const int n = dofs_ / 6;
        for (int i = 0; i < n; ++i) {
            Jqq.block<6, 6>(6 * i, 6 * i) = jacobian_.diag[i].block<6, 6>(6, 0);
            if (i > 0) Jqq.block<6, 6>(6 * i, 6 * (i - 1)) = jacobian_.lower[i].block<6, 6>(6, 0);
            if (i + 1 < n) Jqq.block<6, 6>(6 * i, 6 * (i + 1)) = jacobian_.upper[i].block<6, 6>(6, 0);
        }
        iteration_.compute(psiTM_ * Jqq * psi_);
    }

    void reconstruct(const double* z, double* y) const {
        Eigen::VectorXd q = phi_ * Eigen::Map<const Eigen::VectorXd>(z, m_);
        if (psi_.cols() > 0) q += psi_ * zeta_;
        const Eigen::VectorXd v = phi_ * Eigen::Map<const Eigen::VectorXd>(z + m_, m_);
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) y[12 * i + j] = q[6 * i + j], y[12 * i + 6 + j] = v[6 * i + j];
    }

    void accelerations(double t, Eigen::VectorXd& qdd) {
        reconstruct(z_work_, y_.data());
        model_.stateDerivative(t, y_.data(), ydot_.data());
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) qdd[6 * i + j] = ydot_[12 * i + 6 + j];
    }

    void reducedRhs(double t, const double* z, double* zdot) {
        z_work_ = z;
        Eigen::VectorXd qdd(dofs_);
        accelerations(t, qdd);
        // ζ: Ψᵀ M q̈ = 0 by Newton's iteration from the last ζ (a few iterations: the matrix
        // is refreshed every output interval), to well below DOPRI5's tolerances
        for (int it = 0; psi_.cols() > 0 && it < kMaxQuasiStaticIterations; ++it) {
            const Eigen::VectorXd residual = psiTM_ * qdd;
            const Eigen::VectorXd step = iteration_.solve(residual);
            zeta_ -= step;
            accelerations(t, qdd);
            if (step.lpNorm<Eigen::Infinity>() <= kQuasiStaticTolerance * std::max(1e-9, zeta_.lpNorm<Eigen::Infinity>())) break;
            if (it >= kSlowIterations) slowIterations_ = true;
        }
        for (int k = 0; k < m_; ++k) zdot[k] = z[m_ + k];
        Eigen::Map<Eigen::VectorXd>(zdot + m_, m_) = phiTM_ * qdd;  // η̈ = Φᵀ M q̈
    }

    static constexpr int kMaxQuasiStaticIterations = 30;
    static constexpr double kQuasiStaticTolerance = 1e-12;
    static constexpr int kSlowIterations = 3;
    bool slowIterations_ = true;

    const Model& model_;
    int dofs_, m_ = 0;
    Eigen::MatrixXd phi_, phiTM_, psi_, psiTM_;
    Eigen::PartialPivLU<Eigen::MatrixXd> iteration_;
    Eigen::VectorXd zeta_;
    BlockJacobian jacobian_;
    const double* z_work_ = nullptr;
    std::vector<double> y_, ydot_, z_;
    std::unique_ptr<Stepper> inner_;
};

}  // namespace

std::unique_ptr<Stepper> makeModalStepper(const Model& model, const SolverOptions& options, double outputInterval,
                                          const double* y0) {
    return std::make_unique<ModalStepper>(model, options, outputInterval, y0);
}

}  // namespace rfem
