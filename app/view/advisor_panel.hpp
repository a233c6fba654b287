// The viewer's "Model advisor": the error budget of the current settings and the cheapest model
// within a tolerance (studies/advisor.hpp, as `rfem advise`), computed on a thread of its own
// so that the window stays live, drawn as bars per cause and trace, and a button that applies
// the recommendation to the edited scene (which re-solves it).
#pragma once

#include <array>
#include <future>
#include <optional>
#include <string>

#include "rfem/scene.hpp"
#include "rfem/studies/advisor.hpp"

namespace rfem::view {

/// The scene with the recommendation's overrides applied (through the scene's text, checked as
/// `--set` checks them). Throws SceneError if the scene refuses them.
Scene applyAdvice(const Scene& scene, const studies::Advice& advice);

/// Where a relative error sits on the panel's bars: log10 from 1e-8 (empty) to 1 (full), in [0, 1].
float errorBarFraction(double relativeError);

class AdvisorPanel {
public:
    /// Draws the panel (ImGui, inside a window). Returns true when the recommendation was
    /// applied to `scene`.
    bool draw(Scene& scene);

private:
    void start(const Scene& scene);

    double tolerance_ = 0.01;
    std::array<bool, 4> traces_{true, true, true, true};
    std::future<studies::Advice> running_;  // its destructor waits for a running advice
    std::optional<studies::Advice> advice_;
    std::string error_;
};

}  // namespace rfem::view
