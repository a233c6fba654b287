// Dormand–Prince 5(4): explicit, adaptive (local extrapolation, FSAL), with Hairer's dense
// output of order 4 for the output times. With solver.fixed_step = true it takes fixed steps
// of solver.dt instead (for convergence studies).
#include <cmath>
#include <sstream>
#include <vector>

#include "stepper.hpp"

namespace rfem {
namespace {

// Butcher tableau
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
// difference of the 5th- and 4th-order weights: the local error estimate
constexpr double err1 = 71.0 / 57600, err3 = -71.0 / 16695, err4 = 71.0 / 1920, err5 = -17253.0 / 339200,
                 err6 = 22.0 / 525, err7 = -1.0 / 40;
// dense output (Hairer, Nørsett & Wanner, Solving ODEs I, DOPRI5's continuous extension)
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

}  // namespace

class Dopri5Stepper final : public Stepper {
public:
    Dopri5Stepper(OdeRhs f, size_t size, const SolverOptions& options, double outputInterval, const double* y0)
        : f_(std::move(f)), options_(options), size_(size) {
        for (auto* v : {&y_, &y1_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &tmp_, &r1_, &r2_, &r3_, &r4_, &r5_})
            v->assign(size_, 0.0);
        y_.assign(y0, y0 + size_);
        rhs(0.0, y_.data(), k1_.data());
        if (options.fixedStep) {
            h_ = outputInterval / std::max(1.0, std::ceil(outputInterval / options.dt - 1e-9));
        } else {
            // a first step from the scale of the solution and of its derivative
            double d0 = 0.0, d1n = 0.0;
            for (size_t k = 0; k < size_; ++k) {
                const double sc = options.atol + options.rtol * std::abs(y_[k]);
                d0 += (y_[k] / sc) * (y_[k] / sc);
                d1n += (k1_[k] / sc) * (k1_[k] / sc);
            }
            h_ = (d0 < 1e-10 || d1n < 1e-10) ? 1e-6 : 0.01 * std::sqrt(d0 / d1n);
            h_ = std::min(h_, outputInterval);
        }
    }

    void advanceTo(double tout, double* y) override {
        if (options_.fixedStep) {
            const long m = stepsAcross(t_, tout, h_);
            const double h = (tout - t_) / static_cast<double>(m), t0 = t_;
            for (long k = 0; k < m; ++k) {
                attempt(t0 + static_cast<double>(k) * h, h);
                accept(t0 + static_cast<double>(k + 1) * h, h);
            }
            t_ = tout;
            std::copy(y_.begin(), y_.end(), y);
            return;
        }
        while (t_ < tout) {
            const double err = attempt(t_, h_);
            if (!std::isfinite(err)) {
                if (h_ < 1e-14) throw StepperFailure("dopri5: non-finite solution; the step cannot be reduced further", t_);
                h_ *= 0.1;
                ++stats_.rejectedSteps;
                continue;
            }
            const double factor = std::min(5.0, std::max(0.2, 0.9 * std::pow(std::max(err, 1e-10), -0.2)));
            if (err <= 1.0) {
                tPrev_ = t_;
                accept(t_ + h_, h_);
                h_ *= factor;
            } else {
                ++stats_.rejectedSteps;
                h_ *= std::min(1.0, factor);
                if (h_ < 1e-12 * std::max(1.0, std::abs(t_))) {
                    std::ostringstream msg;
                    msg << "dopri5: step size underflow (" << h_ << " s) at t = " << t_ << " s";
                    throw StepperFailure(msg.str(), t_);
                }
            }
            if (stats_.steps + stats_.rejectedSteps > options_.maxSteps)
                throw StepperFailure("dopri5: more than solver.max_steps steps", t_);
        }
        interpolate(tout, y);
    }

    RunStats stats() const override { return stats_; }

    void restartFrom(double t, const double* y) override {
        t_ = tPrev_ = t;  // an adaptive step may have run past t: it is taken again
        y_.assign(y, y + size_);
        rhs(t, y_.data(), k1_.data());
    }

private:
    void rhs(double t, const double* y, double* f) {
        f_(t, y, f);
        ++stats_.rhsEvaluations;
    }

    // One step of size h from (t, y_): stages k2..k7 and y1_, returns the scaled error norm.
    double attempt(double t, double h) {
        const size_t N = size_;
        for (size_t k = 0; k < N; ++k) tmp_[k] = y_[k] + h * a21 * k1_[k];
        rhs(t + c2 * h, tmp_.data(), k2_.data());
        for (size_t k = 0; k < N; ++k) tmp_[k] = y_[k] + h * (a31 * k1_[k] + a32 * k2_[k]);
        rhs(t + c3 * h, tmp_.data(), k3_.data());
        for (size_t k = 0; k < N; ++k) tmp_[k] = y_[k] + h * (a41 * k1_[k] + a42 * k2_[k] + a43 * k3_[k]);
        rhs(t + c4 * h, tmp_.data(), k4_.data());
        for (size_t k = 0; k < N; ++k)
            tmp_[k] = y_[k] + h * (a51 * k1_[k] + a52 * k2_[k] + a53 * k3_[k] + a54 * k4_[k]);
        rhs(t + c5 * h, tmp_.data(), k5_.data());
        for (size_t k = 0; k < N; ++k)
            tmp_[k] = y_[k] + h * (a61 * k1_[k] + a62 * k2_[k] + a63 * k3_[k] + a64 * k4_[k] + a65 * k5_[k]);
        rhs(t + h, tmp_.data(), k6_.data());
        for (size_t k = 0; k < N; ++k)
            y1_[k] = y_[k] + h * (b1 * k1_[k] + b3 * k3_[k] + b4 * k4_[k] + b5 * k5_[k] + b6 * k6_[k]);
        rhs(t + h, y1_.data(), k7_.data());  // FSAL: k1 of the next step
        double sum = 0.0;
        for (size_t k = 0; k < N; ++k) {
            const double e = h * (err1 * k1_[k] + err3 * k3_[k] + err4 * k4_[k] + err5 * k5_[k] + err6 * k6_[k] + err7 * k7_[k]);
            const double sc = options_.atol + options_.rtol * std::max(std::abs(y_[k]), std::abs(y1_[k]));
            sum += (e / sc) * (e / sc);
        }
        return N ? std::sqrt(sum / static_cast<double>(N)) : 0.0;
    }

    void accept(double tNew, double h) {
        // dense output coefficients of the step [t_, tNew]
        for (size_t k = 0; k < size_; ++k) {
            const double dy = y1_[k] - y_[k], bspl = h * k1_[k] - dy;
            r1_[k] = y_[k];
            r2_[k] = dy;
            r3_[k] = bspl;
            r4_[k] = dy - h * k7_[k] - bspl;
            r5_[k] = h * (d1 * k1_[k] + d3 * k3_[k] + d4 * k4_[k] + d5 * k5_[k] + d6 * k6_[k] + d7 * k7_[k]);
        }
        y_.swap(y1_);
        k1_.swap(k7_);
        t_ = tNew;
        ++stats_.steps;
        stats_.lastStepSize = h;
    }

    void interpolate(double t, double* y) const {
        const double h = t_ - tPrev_;
        if (t >= t_ || h <= 0.0) {
            std::copy(y_.begin(), y_.end(), y);
            return;
        }
        const double s = (t - tPrev_) / h, s1 = 1.0 - s;
        for (size_t k = 0; k < size_; ++k) y[k] = r1_[k] + s * (r2_[k] + s1 * (r3_[k] + s * (r4_[k] + s1 * r5_[k])));
    }

    OdeRhs f_;
    SolverOptions options_;
    size_t size_;
    double t_ = 0.0, tPrev_ = 0.0, h_ = 0.0;
    std::vector<double> y_, y1_, k1_, k2_, k3_, k4_, k5_, k6_, k7_, tmp_, r1_, r2_, r3_, r4_, r5_;
    RunStats stats_;
};

std::unique_ptr<Stepper> makeDopri5Stepper(const Model& model, const SolverOptions& options,
                                           double outputInterval, const double* y0) {
    return makeDopri5Stepper([&model](double t, const double* y, double* f) { model.stateDerivative(t, y, f); },
                             static_cast<size_t>(model.stateSize()), options, outputInterval, y0);
}

std::unique_ptr<Stepper> makeDopri5Stepper(OdeRhs rhs, size_t size, const SolverOptions& options,
                                           double outputInterval, const double* y0) {
    return std::make_unique<Dopri5Stepper>(std::move(rhs), size, options, outputInterval, y0);
}

}  // namespace rfem
