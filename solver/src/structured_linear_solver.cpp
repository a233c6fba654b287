#include "structured_linear_solver.hpp"

namespace rfem {

SUNLinearSolver StructuredLinearSolver::create(SUNContext ctx) {
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S) return nullptr;
    S->content = this;
    S->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; };
    S->ops->solve = [](SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
        auto* me = static_cast<StructuredLinearSolver*>(ls->content);
        if (me->refresh() < 0) return -1;
        N_VScale(1.0, b, x);
        me->newton_.solveFirstOrder(N_VGetArrayPointer(x));
        return 0;
    };
    S->ops->free = [](SUNLinearSolver ls) {
        ls->content = nullptr;
        SUNLinSolFreeEmpty(ls);
        return 0;
    };
    return S;
}

int StructuredLinearSolver::refresh() {
    double gamma = 0.0, t = 0.0;
    long steps = 0, failures = 0;
    N_Vector y = nullptr;
    if (probe_.gamma(gamma) < 0 || probe_.steps(steps) < 0 || probe_.convergenceFailures(failures) < 0) return -1;
    const bool newJacobian = !factored_ || steps - jacobianStep_ >= kJacobianAge || failures != convergenceFailures_;
    if (newJacobian) {
        if (probe_.time(t) < 0 || probe_.state(y) < 0) return -1;
        model_.stateJacobian(t, N_VGetArrayPointer(y), blocks_);
        ++jacobians_;
        jacobianStep_ = steps;
        convergenceFailures_ = failures;
    }
    if (newJacobian || gamma != factoredGamma_) {
        newton_.factorFirstOrder(blocks_, gamma);
        factoredGamma_ = gamma;
        factored_ = true;
    }
    return 0;
}

}  // namespace rfem
