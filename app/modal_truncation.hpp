// What the modal method's projection costs on a run: its tip traces against those of the full
// model, integrated by the same DOPRI5 at the same tolerances, so that the difference is the
// truncation to the first m modes and not a difference of integrators.
#pragma once

#include <string>

#include "rfem/model.hpp"
#include "rfem/scene.hpp"
#include "rfem/studies/tip_series.hpp"

namespace rfem::app {

struct ModalTruncation {
    bool measured = false;
    std::string why;                     ///< If not measured: the full model's failure.
    studies::TraceComparison difference; ///< max |modal − full| per trace (U2, U3, θ, U).
    double fullCpuSeconds = 0.0;         ///< CPU time of the full model's run [s].
};

/// Runs the full model of `scene` (model.variant as given, every DOF) with solver.method
/// dopri5 and the scene's rtol and atol, and compares the tip traces of the modal run with it.
ModalTruncation measureModalTruncation(const Model& model, const Scene& scene, const studies::TipSeries& modal);

}  // namespace rfem::app
