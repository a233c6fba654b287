// Classical fourth-order Runge–Kutta with a fixed step (the paper's method).
#include <cmath>
#include <vector>

#include "stepper.hpp"

namespace rfem {
namespace {

class Rk4Stepper final : public Stepper {
public:
    Rk4Stepper(const Model& model, const SolverOptions& options, double outputInterval)
        : model_(model), size_(static_cast<size_t>(model.stateSize())), maxSteps_(options.maxSteps) {
        // whole steps per output interval, so that every output time is hit exactly
        const double substeps = std::ceil(outputInterval / options.dt - 1e-9);
        h_ = outputInterval / std::max(1.0, substeps);
        for (auto* v : {&k1_, &k2_, &k3_, &k4_, &tmp_}) v->resize(size_);
    }

    void advanceTo(double tout, double* y) override {
        const double t0 = t_;
        const long m = stepsAcross(t0, tout, h_);
        const double h = (tout - t0) / static_cast<double>(m);
        for (long k = 0; k < m; ++k) {
            t_ = t0 + static_cast<double>(k) * h;
            step(h, y);
        }
        t_ = tout;
    }

    RunStats stats() const override { return stats_; }
    // keeps no memory but the time: y comes with each call
    void restartFrom(double t, const double*) override { t_ = t; }

private:
    void step(double h, double* y) {
        model_.stateDerivative(t_, y, k1_.data());
        for (size_t k = 0; k < size_; ++k) tmp_[k] = y[k] + 0.5 * h * k1_[k];
        model_.stateDerivative(t_ + 0.5 * h, tmp_.data(), k2_.data());
        for (size_t k = 0; k < size_; ++k) tmp_[k] = y[k] + 0.5 * h * k2_[k];
        model_.stateDerivative(t_ + 0.5 * h, tmp_.data(), k3_.data());
        for (size_t k = 0; k < size_; ++k) tmp_[k] = y[k] + h * k3_[k];
        model_.stateDerivative(t_ + h, tmp_.data(), k4_.data());
        for (size_t k = 0; k < size_; ++k)
            y[k] += h / 6.0 * (k1_[k] + 2.0 * (k2_[k] + k3_[k]) + k4_[k]);
        ++stats_.steps;
        stats_.rhsEvaluations += 4;
        if (stats_.steps > maxSteps_)
            throw StepperFailure("the step budget solver.max_steps = " + std::to_string(maxSteps_) + " is used up", t_);
        stats_.lastStepSize = h;
    }

    const Model& model_;
    size_t size_;
    double h_ = 0.0, t_ = 0.0;
    std::vector<double> k1_, k2_, k3_, k4_, tmp_;
    RunStats stats_;
    long maxSteps_;
};

}  // namespace

std::unique_ptr<Stepper> makeRk4Stepper(const Model& model, const SolverOptions& options,
                                        double outputInterval) {
    return std::make_unique<Rk4Stepper>(model, options, outputInterval);
}

}  // namespace rfem
