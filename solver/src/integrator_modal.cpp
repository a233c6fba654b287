// The modal method (named by the paper as an alternative): q = Φ η on the first m
// eigenvectors of (M, K) at the undeformed state, mass-normalised (ΦᵀMΦ = I). The reduced
// equations η̈ = Φᵀ M q̈(t, Φη, Φη̇) keep every term of (38) — B, C, F and Ω evaluated on the
// reconstructed q — and are integrated by DOPRI5 with solver.rtol/atol. Dropping the modes
// above ω_m removes the stiffness, so steps are limited by accuracy, not by ω_max; what it
// costs is the truncation error, which `rfem run` reports and `rfem bench` charts against the
// full model.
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
        y_.resize(2 * static_cast<size_t>(dofs_));
        ydot_.resize(y_.size());
        inner_ = makeDopri5Stepper([this](double t, const double* z, double* zdot) { reducedRhs(t, z, zdot); },
                                   z0.size(), options, outputInterval, z0.data());
        z_ = z0;
    }

    void advanceTo(double tout, double* y) override {
        inner_->advanceTo(tout, z_.data());
        reconstruct(z_.data(), y);
    }

    RunStats stats() const override { return inner_->stats(); }

    void restartFrom(double t, const double* y) override {
        z_ = project(y);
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
        const NaturalModes modes = naturalModes(model_, m_);
        phi_ = modes.shapes;  // ΦᵀMΦ = I
        phiTM_ = phi_.transpose() * massDiagonal(model_).asDiagonal();
    }

    void reconstruct(const double* z, double* y) const {
        const Eigen::VectorXd q = phi_ * Eigen::Map<const Eigen::VectorXd>(z, m_);
        const Eigen::VectorXd v = phi_ * Eigen::Map<const Eigen::VectorXd>(z + m_, m_);
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) y[12 * i + j] = q[6 * i + j], y[12 * i + 6 + j] = v[6 * i + j];
    }

    void reducedRhs(double t, const double* z, double* zdot) {
        reconstruct(z, y_.data());
        model_.stateDerivative(t, y_.data(), ydot_.data());
        Eigen::VectorXd qdd(dofs_);
        for (int i = 0; i < dofs_ / 6; ++i)
            for (int j = 0; j < 6; ++j) qdd[6 * i + j] = ydot_[12 * i + 6 + j];
        for (int k = 0; k < m_; ++k) zdot[k] = z[m_ + k];
        Eigen::Map<Eigen::VectorXd>(zdot + m_, m_) = phiTM_ * qdd;  // η̈ = Φᵀ M q̈
    }

    const Model& model_;
    int dofs_, m_ = 0;
    Eigen::MatrixXd phi_, phiTM_;
    std::vector<double> y_, ydot_, z_;
    std::unique_ptr<Stepper> inner_;
};

}  // namespace

std::unique_ptr<Stepper> makeModalStepper(const Model& model, const SolverOptions& options, double outputInterval,
                                          const double* y0) {
    return std::make_unique<ModalStepper>(model, options, outputInterval, y0);
}

}  // namespace rfem
