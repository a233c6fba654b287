// A sweep as a whole: the scene, its points and the metrics to record, and the run of one point
// into its CSV row. Every executor of a sweep (threads here, MPI ranks in the app) runs points
// through this, so their rows are the same bytes (but for the CPU time, a measurement).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rfem/scene.hpp"
#include "rfem/studies/sweep_csv.hpp"
#include "rfem/studies/sweep_plan.hpp"

namespace rfem::studies {

/// Runs the scene text with `overrides` (as --set) and measures it; `initialState` as
/// RunControl::initialState (empty: from rest). Never throws for a bad combination of values:
/// that is an "invalid" point.
SweepPointResult runSweepPoint(const std::string& sceneText, const std::string& sceneName,
                               const std::vector<std::string>& overrides, const std::atomic<bool>* cancel = nullptr,
                               const std::vector<double>& initialState = {});

class SweepStudy {
public:
    /// `scene` with any fixed --set already applied; `metrics` from parseMetricList.
    SweepStudy(const Scene& scene, std::string sceneName, SweepPlan plan, std::vector<std::string> metrics);

    const SweepPlan& plan() const { return plan_; }
    const std::vector<std::string>& metrics() const { return metrics_; }
    const std::string& sceneName() const { return sceneName_; }
    size_t size() const { return plan_.size(); }

    /// The CSV's first line: "# rfem sweep: scene digest <16 hex digits>; <scene name>", the
    /// digest (FNV-1a 64) of the scene as sceneToToml writes it, so a resumed sweep knows that
    /// the rows it finds are of this scene.
    std::string preamble() const;
    std::string digest() const { return digest_; }
    /// Comment lines ("# …\n" each) written after the preamble: how the sweep was made (the
    /// provenance of its scene, its --vary options); not part of the resume check.
    void setProvenanceComments(std::string lines) { provenanceComments_ = std::move(lines); }
    const std::string& provenanceComments() const { return provenanceComments_; }
    std::string header() const;

    /// Runs point `point` (< size()) and returns its CSV row (no newline).
    std::string runPoint(size_t point, const std::atomic<bool>* cancel = nullptr) const;

private:
    std::string sceneText_, sceneName_, digest_, provenanceComments_;
    SweepPlan plan_;
    std::vector<std::string> metrics_;
};

}  // namespace rfem::studies
