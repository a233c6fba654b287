// Owners of SUNDIALS handles and the call check shared by the SUNDIALS-based methods.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <memory>
#include <string>
#include <type_traits>

#include "stepper.hpp"

namespace rfem::sundials {

struct ContextDeleter { void operator()(SUNContext c) const { SUNContext_Free(&c); } };
struct VectorDeleter { void operator()(_generic_N_Vector* v) const { N_VDestroy(v); } };
struct MatrixDeleter { void operator()(_generic_SUNMatrix* m) const { SUNMatDestroy(m); } };
struct SolverDeleter { void operator()(_generic_SUNLinearSolver* s) const { SUNLinSolFree(s); } };

using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<_generic_N_Vector, VectorDeleter>;
using Matrix = std::unique_ptr<_generic_SUNMatrix, MatrixDeleter>;
using LinearSolver = std::unique_ptr<_generic_SUNLinearSolver, SolverDeleter>;

/// SUNDIALS zeroes its counters when a solver is re-initialised (Stepper::restartFrom): this
/// keeps the totals of the run across restarts.
class RunningTotals {
public:
    /// Call with the counters since the last (re-)initialisation, just before re-initialising.
    void beforeRestart(const RunStats& sinceStart) { addCounters(before_, sinceStart); }
    /// The totals: `sinceStart` plus all before, plus Jacobians counted outside SUNDIALS.
    RunStats total(RunStats sinceStart, long ownJacobians) const {
        addCounters(sinceStart, before_);
        sinceStart.jacobianEvaluations += ownJacobians;
        return sinceStart;
    }

private:
    RunStats before_;
};

/// Throws StepperFailure naming the method and the function when a SUNDIALS call fails.
inline void check(int flag, const char* method, const char* function) {
    if (flag < 0) throw StepperFailure(std::string(method) + ": " + function + " returned " + std::to_string(flag), 0.0);
}

/// Throws StepperFailure when a SUNDIALS constructor returns null; else returns the handle.
template <class T>
T* checkHandle(T* handle, const char* method, const char* function) {
    if (!handle) throw StepperFailure(std::string(method) + ": " + function + " failed", 0.0);
    return handle;
}

}  // namespace rfem::sundials
