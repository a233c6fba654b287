// A matrix-embedded SUNLinearSolver over NewtonSystem for SUNDIALS integrators (CVODE BDF,
// ARKODE DIRK). SUNDIALS calls no setup for such solvers, so solve decides itself, as the
// integrators' own matrix-based paths do: a new Jacobian after a convergence failure or
// every kJacobianAge steps, a new factorisation whenever γ has changed.
#pragma once

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

#include <functional>

#include "newton_system.hpp"

namespace rfem {

/// What the solver asks the integrator it serves; each returns < 0 on failure.
struct IntegratorProbe {
    std::function<int(double& gamma)> gamma;
    std::function<int(double& t)> time;
    std::function<int(N_Vector& y)> state;
    std::function<int(long& steps)> steps;
    std::function<int(long& failures)> convergenceFailures;
};

class StructuredLinearSolver {
public:
    static constexpr long kJacobianAge = 50;

    StructuredLinearSolver(const Model& model, IntegratorProbe probe) : model_(model), probe_(std::move(probe)) {}
    /// A new SUNLinearSolver bound to this object (which must outlive it); null on failure.
    SUNLinearSolver create(SUNContext ctx);
    long jacobianEvaluations() const { return jacobians_; }

private:
    int refresh();

    const Model& model_;
    IntegratorProbe probe_;
    BlockJacobian blocks_;
    NewtonSystem newton_;
    bool factored_ = false;
    double factoredGamma_ = 0.0;
    long jacobianStep_ = 0, convergenceFailures_ = 0, jacobians_ = 0;
};

}  // namespace rfem
