// `rfem advise`: the cheapest model of a scene whose estimated error against the physical link
// (error_budget.hpp) is within a tolerance on the chosen traces. The probes: the scene as given
// and at h/2; linear, nonlinear and exact at n/2, n, 2n, 4n on an accurate common setting
// (gauss6 at half the proposed step); then, for the model candidates within the tolerance, gauss6
// at 1, 2 and 4 times the proposed step, and the reductions (modal with 6 and 12 modes, planar
// coordinates) tried through scene overrides, "not applicable" where the scene refuses them.
// Every probe runs on the executor's workers under a CPU budget. Prints nothing.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rfem/scene.hpp"
#include "rfem/studies/error_budget.hpp"
#include "rfem/studies/executor.hpp"
#include "rfem/studies/scene_edit.hpp"

namespace rfem::studies {

struct AdviseOptions {
    double tolerance = 0.01;                   ///< Relative to each trace's peak, in (0, 1).
    std::array<bool, 4> traces{true, true, true, true};  ///< U2, U3, θ, U judged.
    double budgetSeconds = 60.0;               ///< CPU of one probe before it is cancelled, > 0.
    std::string sceneName;                     ///< In messages.
};

/// The error budget of one model and setting, by cause, with its predicted total.
struct BudgetRow {
    std::string label;          ///< e.g. "nonlinear, n = 6, gauss6 dt = 0.05 s".
    TraceErrors integration, discretisation, variant, reduction, total;
    bool hasReduction = false;
    double cpuSeconds = kNotMeasured;  ///< Of one run at its setting.
};

/// What the advisor found: the two budgets, the keys to change (with why) and a line of
/// reasoning per choice.
struct Advice {
    BudgetRow given, recommended;
    bool meetsTolerance = false;   ///< The recommendation's predicted total ≤ tolerance.
    Variant variant = Variant::Nonlinear;  ///< The recommendation's model.variant ...
    int n = 0;                     ///< ... and beam.n.
    std::vector<std::string> overrides;  ///< "key=value" of the recommendation over the scene.
    std::vector<KeyEdit> edits;    ///< The same, for --write.
    std::vector<std::string> reasoning;  ///< One line per choice.
    std::vector<std::string> modelTable;  ///< Lines: each variant and n on the probe setting, its error and CPU.
    std::string truthNote;         ///< How the truth was obtained (runs, orders, asymptotic or not).
    int probes = 0;                ///< Solver runs made.
    double probeCpuSeconds = 0.0;  ///< Their CPU in all.
};

/// Throws std::invalid_argument for options out of range (before any run) and
/// std::runtime_error when the truth cannot be formed (the exact runs failed).
Advice advise(const Scene& scene, const AdviseOptions& options, Executor& executor);

/// The table of a budget row (several lines): per cause and trace, relative and absolute.
std::string budgetTable(const BudgetRow& row, const std::array<bool, 4>& traces);

}  // namespace rfem::studies
