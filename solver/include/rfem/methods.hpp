// The registry of integration methods, Jacobians and model variants: one row each, from which
// the scene loader, the run summary, the viewer's lists, the studies and the help texts read.
// Adding a method is one enum value, one row here (method_registry.cpp) and one case in the
// factory (simulation.cpp), which the compiler checks (-Wswitch).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace rfem {

/// The integration methods (scene key `solver.method`).
enum class Method {
    Rk4,         ///< Classical RK4, fixed step (the paper's).
    Dopri5,      ///< Dormand–Prince 5(4): adaptive with dense output, or fixed step.
    Newmark,     ///< Newmark average acceleration or HHT-α, fixed step, Newton.
    Gauss6,      ///< Three-stage Gauss–Legendre collocation: order 6, A-stable, symmetric.
    Radau5,      ///< Three-stage Radau IIA collocation: order 5, L-stable.
    CvodeBdf,    ///< SUNDIALS CVODE, variable-order BDF.
    ArkodeDirk,  ///< SUNDIALS ARKODE, L-stable ESDIRK.
    Modal,       ///< The paper's modal method: the first modes of (M, K), integrated by DOPRI5.
    Static,      ///< Not a time integrator: the equilibrium of the loads and gravity with the
                 ///< base frozen at t = 0, by Newton with load stepping (one output row).
};

/// How a method uses `solver.dt`.
enum class StepUse {
    FixedExplicit,       ///< Fixed explicit steps of at most one output interval, held to a
                         ///< stability limit (rk4; dopri5 with solver.fixed_step).
    FixedWithinOutput,   ///< Fixed implicit steps of at most one output interval (newmark).
    FixedSpanningOutputs,///< Fixed implicit steps of any length, outputs interpolated (gauss6, radau5).
    Adaptive,            ///< dt is not used: the step follows the tolerances.
};

/// One row of the method registry.
struct MethodInfo {
    Method method;
    const char* name;         ///< Scene spelling, e.g. "gauss6".
    const char* summary;      ///< One line for help texts and lists.
    StepUse stepUse;          ///< With dopri5, the use without solver.fixed_step (adaptive).
    double stabilityRadius;   ///< Explicit steps: the largest ω·dt on the imaginary axis that is
                              ///< stable (rk4 2√2, dopri5 0.99); 0 for implicit methods.
    const char* stabilityFormula;  ///< The radius as written in messages ("2√2"), or "".
    bool integratesExact;     ///< Can integrate model.variant = "exact" (modal cannot).
    bool usesTolerances;      ///< solver.rtol/atol matter (adaptive error control or Newton).
};

/// Every method, in the order the tools list them.
const std::vector<MethodInfo>& methodRegistry();
/// The row of `m`.
const MethodInfo& methodInfo(Method m);
/// Scene spelling of `m` ("rk4", …).
std::string methodName(Method m);
/// Writes the scene spelling.
std::ostream& operator<<(std::ostream& out, Method m);
/// Parses a scene spelling; returns false if unknown.
bool parseMethod(const std::string& name, Method& out);
/// The spellings of every method, in registry order.
std::vector<std::string> methodNames();
/// The names of methodNames() but `excluded`, joined by ", " (for messages that offer them).
std::string methodNamesOtherThan(Method excluded);

/// How the implicit methods get their Jacobian (scene key `solver.jacobian`).
enum class JacobianKind {
    Analytic,    ///< The model's block-tridiagonal Jacobian.
    Difference,  ///< Banded difference quotients of the right-hand side.
};
std::string jacobianName(JacobianKind j);
bool parseJacobian(const std::string& name, JacobianKind& out);
std::vector<std::string> jacobianNames();

}  // namespace rfem
