#include "view/advisor_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "rfem/studies/thread_executor.hpp"

namespace rfem::view {
namespace {

constexpr double kProbeBudgetSeconds = 20.0;  // a probe's CPU in the viewer: bounded, the window waits for it on exit

void drawBudgetBars(const studies::BudgetRow& row, const std::array<bool, 4>& traces) {
    ImGui::TextWrapped("%s  (%.3g s CPU a run)", row.label.c_str(), row.cpuSeconds);
    const std::pair<const char*, const studies::TraceErrors*> causes[] = {{"integration", &row.integration},
                                                                          {"n", &row.discretisation},
                                                                          {"variant", &row.variant},
                                                                          {"reduction", &row.reduction},
                                                                          {"total", &row.total}};
    if (!ImGui::BeginTable(row.label.c_str(), 5, ImGuiTableFlags_SizingStretchSame)) return;
    ImGui::TableSetupColumn("cause", ImGuiTableColumnFlags_WidthFixed, 84.0f);
    for (int k = 0; k < 4; ++k) ImGui::TableSetupColumn(studies::kTraceNames[k]);
    ImGui::TableHeadersRow();
    for (const auto& [name, errors] : causes) {
        if (errors == &row.reduction && !row.hasReduction) continue;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        for (int k = 0; k < 4; ++k) {
            ImGui::TableNextColumn();
            if (!traces[k]) continue;
            char text[32];
            const double rel = errors->rel[k];
            if (std::isnan(errors->abs[k]))
                std::snprintf(text, sizeof text, "-");
            else if (std::isnan(rel))
                std::snprintf(text, sizeof text, "stays 0");
            else if (rel >= 1e-4)
                std::snprintf(text, sizeof text, "%.2f %%", 100 * rel);
            else
                std::snprintf(text, sizeof text, "%.1e", rel);
            ImGui::ProgressBar(std::isnan(rel) ? 0.0f : errorBarFraction(rel), ImVec2(-1.0f, 0.0f), text);
        }
    }
    ImGui::EndTable();
}

}  // namespace

Scene applyAdvice(const Scene& scene, const studies::Advice& advice) {
    return parseScene(sceneToToml(scene), "advisor", advice.overrides);
}

float errorBarFraction(double relativeError) {
    if (!(relativeError > 0.0)) return 0.0f;
    return static_cast<float>(std::clamp((std::log10(relativeError) + 8.0) / 8.0, 0.0, 1.0));
}

void AdvisorPanel::start(const Scene& scene) {
    studies::AdviseOptions o;
    o.tolerance = tolerance_, o.traces = traces_, o.budgetSeconds = kProbeBudgetSeconds, o.sceneName = "the edited scene";
    advice_.reset();
    error_.clear();
    running_ = std::async(std::launch::async, [scene, o] {
        studies::ThreadExecutor executor(2);
        return studies::advise(scene, o, executor);
    });
}

bool AdvisorPanel::draw(Scene& scene) {
    const bool busy = running_.valid() && running_.wait_for(std::chrono::seconds(0)) != std::future_status::ready;
    if (running_.valid() && !busy) {
        try {
            advice_ = running_.get();
        } catch (const std::exception& e) {
            error_ = e.what();
        }
    }
    ImGui::SetNextItemWidth(90.0f);
    ImGui::InputDouble("tolerance", &tolerance_, 0.0, 0.0, "%.3g");
    tolerance_ = std::clamp(tolerance_, 1e-6, 0.5);
    for (int k = 0; k < 4; ++k) {
        ImGui::SameLine();
        ImGui::Checkbox(studies::kTraceNames[k], &traces_[k]);
    }
    const bool anyTrace = std::any_of(traces_.begin(), traces_.end(), [](bool b) { return b; });
    ImGui::BeginDisabled(busy || !anyTrace);
    if (ImGui::Button(busy ? "advising..." : "Advise")) start(scene);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("runs linear, nonlinear and exact over n and the steps (a few seconds)");
    if (!error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", error_.c_str());
    if (!advice_) return false;
    const studies::Advice& a = *advice_;
    ImGui::TextDisabled("error against the physical link, relative to each trace's peak (bars: 1e-8 .. 1)");
    ImGui::TextUnformatted("as given:");
    drawBudgetBars(a.given, traces_);
    ImGui::TextUnformatted(a.meetsTolerance ? "recommended:" : "closest (does not meet the tolerance):");
    drawBudgetBars(a.recommended, traces_);
    for (const std::string& line : a.reasoning) {
        ImGui::Bullet();
        ImGui::TextWrapped("%s", line.c_str());
    }
    bool applied = false;
    ImGui::BeginDisabled(a.overrides.empty());
    if (ImGui::Button("Apply the recommendation")) {
        try {
            scene = applyAdvice(scene, a);
            applied = true;
        } catch (const std::exception& e) {
            error_ = e.what();
        }
    }
    ImGui::EndDisabled();
    return applied;
}

}  // namespace rfem::view
