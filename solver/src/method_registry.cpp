// The rows of the method registry (methods.hpp) and how a method uses dt.
#include <ostream>
#include <stdexcept>

#include "rfem/integrators.hpp"
#include "rfem/methods.hpp"

namespace rfem {

const std::vector<MethodInfo>& methodRegistry() {
    static const std::vector<MethodInfo> rows = {
        {Method::Rk4, "rk4", "classical Runge-Kutta, fixed step (the paper's)", StepUse::FixedExplicit, 2.8284271247461903,
         "2√2", true, false},
        // |R(iy)| of Dormand–Prince's fifth-order solution, 1 + z + … + z⁵/120 + z⁶/600, exceeds 1
        // from y = 0.9972 on (1.75 at y = 3.3): the imaginary interval is short
        {Method::Dopri5, "dopri5", "Dormand-Prince 5(4), adaptive with dense output (or fixed step)", StepUse::Adaptive,
         0.99, "0.99", true, true},
        {Method::Newmark, "newmark", "Newmark average acceleration or HHT-alpha, fixed step, Newton",
         StepUse::FixedWithinOutput, 0.0, "", true, true},
        {Method::Gauss6, "gauss6", "Gauss-Legendre collocation, 3 stages: order 6, A-stable, no numerical damping",
         StepUse::FixedSpanningOutputs, 0.0, "", true, true},
        {Method::Radau5, "radau5", "Radau IIA collocation, 3 stages: order 5, L-stable", StepUse::FixedSpanningOutputs,
         0.0, "", true, true},
        {Method::CvodeBdf, "cvode-bdf", "SUNDIALS CVODE, variable-order BDF", StepUse::Adaptive, 0.0, "", true, true},
        {Method::ArkodeDirk, "arkode-dirk", "SUNDIALS ARKODE, L-stable ESDIRK", StepUse::Adaptive, 0.0, "", true, true},
        {Method::Modal, "modal", "the paper's modal method: the first solver.modes modes of (M, K), by DOPRI5",
         StepUse::Adaptive, 0.0, "", false, true},
        // no time steps: dt is not used (as with the adaptive ones), rtol and atol end Newton
        {Method::Static, "static", "static equilibrium of the loads and gravity, base frozen at t = 0 (Newton, load stepping)",
         StepUse::Adaptive, 0.0, "", true, true},
    };
    return rows;
}

const MethodInfo& methodInfo(Method m) {
    for (const MethodInfo& row : methodRegistry())
        if (row.method == m) return row;
    throw std::logic_error("rfem: a method without a registry row");
}

std::string methodName(Method m) { return methodInfo(m).name; }

std::ostream& operator<<(std::ostream& out, Method m) { return out << methodInfo(m).name; }

bool parseMethod(const std::string& name, Method& out) {
    for (const MethodInfo& row : methodRegistry())
        if (name == row.name) {
            out = row.method;
            return true;
        }
    return false;
}

std::vector<std::string> methodNames() {
    std::vector<std::string> names;
    for (const MethodInfo& row : methodRegistry()) names.emplace_back(row.name);
    return names;
}

std::string methodNamesOtherThan(Method excluded) {
    std::string out;
    for (const MethodInfo& row : methodRegistry())
        if (row.method != excluded) out += (out.empty() ? "" : ", ") + std::string(row.name);
    return out;
}

std::string jacobianName(JacobianKind j) { return j == JacobianKind::Analytic ? "analytic" : "difference"; }

bool parseJacobian(const std::string& name, JacobianKind& out) {
    if (name == "analytic") out = JacobianKind::Analytic;
    else if (name == "difference") out = JacobianKind::Difference;
    else return false;
    return true;
}

std::vector<std::string> jacobianNames() { return {"analytic", "difference"}; }

StepUse stepUse(const SolverOptions& o) {
    if (o.method == Method::Dopri5 && o.fixedStep) return StepUse::FixedExplicit;
    return methodInfo(o.method).stepUse;
}

bool fixedStepExplicit(const SolverOptions& o) { return stepUse(o) == StepUse::FixedExplicit; }

bool stepsWithinOutputInterval(const SolverOptions& o) {
    const StepUse use = stepUse(o);
    return use == StepUse::FixedExplicit || use == StepUse::FixedWithinOutput;
}

bool stepsSpanOutputs(Method m) { return methodInfo(m).stepUse == StepUse::FixedSpanningOutputs; }

}  // namespace rfem
