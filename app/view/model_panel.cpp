#include "view/model_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

#include "rfem/analysis.hpp"
#include "rfem/validation.hpp"
#include "view/model_checks.hpp"
#include "view/text_wrap.hpp"

namespace rfem::view {
namespace {

/// The viewer keeps every sample of a run: a longer end time is refused here (a resource
/// limit of the viewer, not a range of the scene).
constexpr double kViewerMaxEndTime = 1e5;

/// The problem validate() finds with `key` in `scene`, or "".
std::string problemWith(const Scene& scene, const std::string& key) {
    for (const ValidationProblem& p : validate(scene.model, scene.solver, scene.time))
        if (p.key == key) return p.key + ": " + p.message;
    return "";
}

/// A number field that reports a change only when the edit is complete (Enter or focus
/// lost), so that typing "1e-6" does not start a run per keystroke, and only when validate()
/// accepts it (the ranges of the scene files); a refused edit is kept in `refused`.
bool inputDouble(Scene& scene, const char* label, const char* key, double& value, const char* format,
                 std::string& refused) {
    double edited = value;
    if (!ImGui::InputDouble(label, &edited, 0.0, 0.0, format, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
    if (edited == value) return false;
    const double previous = value;
    value = edited;
    refused = problemWith(scene, key);
    if (refused.empty()) return true;
    value = previous;
    return false;
}

}  // namespace

bool drawModelPanel(Scene& scene, const ResultsView& results, double peakRotationRad) {
    static std::string refused;  // the last edit validate() refused, shown until the next edit
    bool changed = false;
    int n = scene.model.n;
    if (ImGui::InputInt("n (RFEs)", &n, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue) && n != scene.model.n) {
        const int previous = scene.model.n;
        scene.model.n = n;
        refused = problemWith(scene, "beam.n");
        if (!refused.empty()) {
            scene.model.n = previous;
        } else {
            if (n == 0) scene.model.variant = Variant::Rigid;
            changed = true;
        }
    }

    const std::vector<VariantInfo>& variants = variantRegistry();
    int variant = static_cast<int>(std::find_if(variants.begin(), variants.end(),
                                                [&](const VariantInfo& v) { return v.variant == scene.model.variant; }) -
                                   variants.begin());
    std::string variantItems;
    for (const VariantInfo& v : variants) variantItems += std::string(v.name) + '\0';
    if (ImGui::Combo("variant", &variant, variantItems.c_str()) && variant < static_cast<int>(variants.size())) {
        scene.model.variant = variants[static_cast<size_t>(variant)].variant;
        changed = true;
    }
    if (scene.model.variant == Variant::Exact) {
        // model.sde_rotation: the measure of an SDE's rotation, only the exact variant has one
        const std::vector<std::string> measures = sdeRotationNames();
        int measure = static_cast<int>(std::find(measures.begin(), measures.end(), sdeRotationName(scene.model.sdeRotation)) -
                                       measures.begin());
        std::string measureItems;
        for (const std::string& m : measures) measureItems += m + '\0';
        if (ImGui::Combo("SDE rotation", &measure, measureItems.c_str()) && measure < static_cast<int>(measures.size()) &&
            parseSdeRotation(measures[static_cast<size_t>(measure)], scene.model.sdeRotation))
            changed = true;
    }

    const std::vector<MethodInfo>& methods = methodRegistry();
    int method = static_cast<int>(std::find_if(methods.begin(), methods.end(),
                                               [&](const MethodInfo& m) { return m.method == scene.solver.method; }) -
                                  methods.begin());
    std::string methodItems;
    for (const MethodInfo& m : methods) methodItems += std::string(m.name) + '\0';
    if (ImGui::Combo("method", &method, methodItems.c_str()) && method < static_cast<int>(methods.size())) {
        const Method previous = scene.solver.method;
        scene.solver.method = methods[static_cast<size_t>(method)].method;
        const ModelFigures& f = results.figures;
        scene.solver.dt = proposeStep(scene.solver, previous, scene.time, {f.omegaFirst, f.omegaMax});
        scene.solver.proposeDt = false;  // the dt is now the panel's
        changed = true;
    }
    if (stepsSpanOutputs(scene.solver.method)) {
        if (inputDouble(scene, "dt [s]", "solver.dt", scene.solver.dt, "%.3g", refused))
            changed = true, scene.solver.proposeDt = false;  // a dt of the user's own
        changed |= inputDouble(scene, "Newton rtol", "solver.rtol", scene.solver.rtol, "%.3g", refused);
        changed |= inputDouble(scene, "Newton atol", "solver.atol", scene.solver.atol, "%.3g", refused);
    } else if (stepsWithinOutputInterval(scene.solver)) {
        changed |= inputDouble(scene, "dt [s]", "solver.dt", scene.solver.dt, "%.3g", refused);
    } else {
        changed |= inputDouble(scene, "rtol", "solver.rtol", scene.solver.rtol, "%.3g", refused);
        changed |= inputDouble(scene, "atol", "solver.atol", scene.solver.atol, "%.3g", refused);
    }
    const double endBefore = scene.time.end;
    if (inputDouble(scene, "end time [s]", "time.end", scene.time.end, "%.4g", refused)) {
        if (scene.time.end > kViewerMaxEndTime) {
            refused = "time.end: the viewer keeps every sample: at most " + std::to_string(kViewerMaxEndTime) + " s here";
            scene.time.end = endBefore;
        } else if (const std::string p = problemWith(scene, "time.output_dt"); !p.empty()) {
            refused = p;  // the output interval must stay within the run
            scene.time.end = endBefore;
        } else {
            changed = true;
        }
    }
    if (!refused.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("not taken: %s", refused.c_str());
        ImGui::PopStyleColor();
    }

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
        // wrapped at spaces only: ImGui's wrapping would split "2.5 %" and "1e-3"
        for (const std::string& line : wrapAtSpaces("warning: " + warning, ImGui::GetContentRegionAvail().x,
                                                    [](const std::string& text) { return ImGui::CalcTextSize(text.c_str()).x; }))
            ImGui::TextUnformatted(line.c_str());
        ImGui::PopStyleColor();
    }
    return changed;
}

}  // namespace rfem::view
