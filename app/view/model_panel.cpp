#include "view/model_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "rfem/integrators.hpp"
#include "view/method_step.hpp"
#include "view/model_checks.hpp"

namespace rfem::view {
namespace {

const Variant kVariants[] = {Variant::StaticLinear, Variant::StaticNonlinear, Variant::Linear, Variant::Nonlinear,
                             Variant::Rigid, Variant::Exact};

/// A number field that reports a change only when the edit is complete (Enter or focus
/// lost), so that typing "1e-6" does not start a run per keystroke.
bool inputDouble(const char* label, double& value, const char* format, double lo, double hi) {
    double edited = value;
    if (!ImGui::InputDouble(label, &edited, 0.0, 0.0, format, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
    edited = std::clamp(edited, lo, hi);
    if (edited == value) return false;
    value = edited;
    return true;
}

}  // namespace

bool drawModelPanel(Scene& scene, const ResultsView& results, double peakRotationRad) {
    bool changed = false;
    int n = scene.model.n;
    if (ImGui::InputInt("n (RFEs)", &n, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue) && std::clamp(n, 0, 5000) != scene.model.n) {
        n = std::clamp(n, 0, 5000);
        scene.model.n = n;
        if (n == 0) scene.model.variant = Variant::Rigid;
        changed = true;
    }

    int variant = static_cast<int>(std::find(std::begin(kVariants), std::end(kVariants), scene.model.variant) -
                                   std::begin(kVariants));
    std::string variantItems;
    for (Variant v : kVariants) variantItems += variantName(v) + '\0';
    if (ImGui::Combo("variant", &variant, variantItems.c_str())) {
        scene.model.variant = kVariants[variant];
        changed = true;
    }

    const std::vector<std::string> methods = methodNames();
    int method = static_cast<int>(std::find(methods.begin(), methods.end(), scene.solver.method) - methods.begin());
    std::string methodItems;
    for (const std::string& m : methods) methodItems += m + '\0';
    if (ImGui::Combo("method", &method, methodItems.c_str()) && method < static_cast<int>(methods.size())) {
        const std::string previous = scene.solver.method;
        scene.solver.method = methods[method];
        scene.solver.dt = stepForMethod(scene, previous, results.figures);
        changed = true;
    }
    if (stepsSpanOutputs(scene.solver.method)) {
        changed |= inputDouble("dt [s]", scene.solver.dt, "%.3g", 1e-9, scene.time.end);
        changed |= inputDouble("Newton rtol", scene.solver.rtol, "%.3g", 1e-14, 0.5);
        changed |= inputDouble("Newton atol", scene.solver.atol, "%.3g", 1e-16, 0.5);
    } else if (stepsWithinOutputInterval(scene.solver)) {
        changed |= inputDouble("dt [s]", scene.solver.dt, "%.3g", 1e-9, scene.time.outputInterval);
    } else {
        changed |= inputDouble("rtol", scene.solver.rtol, "%.3g", 1e-14, 0.5);
        changed |= inputDouble("atol", scene.solver.atol, "%.3g", 1e-16, 0.5);
    }
    changed |= inputDouble("end time [s]", scene.time.end, "%.4g", scene.time.outputInterval, 1e5);

    ImGui::Separator();
    const ModelFigures& f = results.figures;
    if (results.model) {
        ImGui::Text("DOFs 6n = %d   (state %d)", f.dofs, 2 * f.dofs);
        ImGui::Text("omega_max = %.4g rad/s   RK4 limit dt < %.3g s", f.omegaMax, f.rk4Limit);
        ImGui::Text("first natural frequency %.4g rad/s", f.omegaFirst);
        ImGui::Text("peak joint rate %.4g rad/s   peak |phi| %.3g rad", f.peakJointRate, peakRotationRad);
        if (results.scene.model.n != scene.model.n || results.scene.model.variant != scene.model.variant)
            ImGui::TextDisabled("(figures of the running model; the edit is queued)");
    } else if (results.phase == RunPhase::Invalid) {
        ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "invalid model: %s", results.message.c_str());
    } else {
        ImGui::TextDisabled("compiling the model...");
    }
    for (const std::string& warning : modelWarnings(scene, f, peakRotationRad)) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.25f, 1.0f));
        ImGui::TextWrapped("warning: %s", warning.c_str());
        ImGui::PopStyleColor();
    }
    return changed;
}

}  // namespace rfem::view
