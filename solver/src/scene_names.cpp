// The names scene files use for variants and methods, and how each method uses dt (model.hpp,
// integrators.hpp), apart from the model and the integrators, so that the scene library stands
// alone (solver/CMakeLists.txt).
#include "rfem/integrators.hpp"
#include "rfem/model.hpp"

namespace rfem {
namespace {

struct VariantSpelling {
    Variant variant;
    const char* name;
};
constexpr VariantSpelling kVariants[] = {
    {Variant::StaticLinear, "static-linear"}, {Variant::StaticNonlinear, "static-nonlinear"},
    {Variant::Linear, "linear"},              {Variant::Nonlinear, "nonlinear"},
    {Variant::Rigid, "rigid"},                {Variant::Exact, "exact"},
};

}  // namespace

std::string variantName(Variant v) {
    for (const auto& s : kVariants)
        if (s.variant == v) return s.name;
    return "?";
}

bool parseVariant(const std::string& name, Variant& out) {
    for (const auto& s : kVariants)
        if (name == s.name) {
            out = s.variant;
            return true;
        }
    return false;
}

std::vector<std::string> methodNames() { return {"rk4", "dopri5", "newmark", "gauss6", "radau5", "cvode-bdf", "arkode-dirk", "modal"}; }

bool fixedStepExplicit(const SolverOptions& o) { return o.method == "rk4" || (o.method == "dopri5" && o.fixedStep); }

bool stepsWithinOutputInterval(const SolverOptions& o) { return fixedStepExplicit(o) || o.method == "newmark"; }

bool stepsSpanOutputs(const std::string& method) { return method == "gauss6" || method == "radau5"; }

std::string methodNamesOtherThan(const std::string& excluded) {
    std::string out;
    for (const std::string& m : methodNames())
        if (m != excluded) out += (out.empty() ? "" : ", ") + m;
    return out;
}

}  // namespace rfem
