// The UI thread's state of the viewer: owned by the UI thread alone, read and changed by the
// panels. The only link to the worker is `handoff` (see solver_handoff.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/camera_frames.hpp"
#include "render/draw_list.hpp"
#include "render/link_fields.hpp"
#include "rfem/scene.hpp"
#include "view/playback.hpp"
#include "view/run_overlays.hpp"
#include "view/solver_handoff.hpp"

namespace rfem::view {

/// Which traces the tip-trace panel shows and over which time range.
struct TracesPanelState {
    bool showU2 = true, showU3 = true, showTheta = false, showU = false;
    bool followFront = true;   ///< The time axis spans [0, max(front, end)] until zoomed.
    double tMin = 0.0, tMax = 30.0;  ///< Shown time range when zoomed [s].
};

/// The keyframe drag in progress in the profile editor.
struct ProfileEditorState {
    int dragJoint = -1, dragKnot = -1;
    int selectedJoint = 0;
    std::string conversionNote;  ///< How far the last kind change moved the motion (describeConversion).
};

struct ViewerState {
    SolverHandoff* handoff = nullptr;
    std::string scenePath;     ///< Where "save scene" writes.
    Scene editedScene;         ///< The scene as edited; every change is submitted.
    std::string editError;     ///< Why the last edit was not submitted (invalid profile, or
                               ///< the pre-flight estimate exceeds the machine).
    std::string runEstimate;   ///< The pre-flight estimate of the edited scene's run (preflight.hpp).
    std::string largeRunWarning;  ///< Non-empty: the edited run is above the thresholds and waits
                                  ///< for confirmLargeRun().

    ResultsView results;       ///< Current run (copied from the hand-off each frame).
    TraceColumns traces;       ///< Its traces as columns.
    RunOverlays overlays;      ///< Runs kept beside the current one, to compare (run_overlays.hpp).
    bool keepCurrentRun = false;  ///< Pin the current run in `overlays` once a new run replaces it.
    double peakRotation = 0.0; ///< Largest |φ| of the current run so far [rad].

    Playback playback;
    render::Camera camera;
    bool cameraFramed = false; ///< Framed on the manipulator once it was first drawn.
    bool resetViewRequested = false;
    render::CameraFrame cameraFrame = render::CameraFrame::Fixed;  ///< The frame the camera rides in.
    render::LinkField colorField = render::LinkField::BendingMoment;  ///< What the link is coloured by.
    double fieldLo = 0.0, fieldHi = 0.0;  ///< The colour scale: the range met so far in this run.
    std::uint64_t fieldRangeGeneration = 0;  ///< The run the range belongs to (0: none).
    double trailSeconds = 2.0;           ///< Length of the tip's fading trail [s] (0: none).
    render::Bounds framedSubject;  ///< What the camera was framed on, in the camera frame [m]; the grid spans it.
    double magnify = 10.0;     ///< Deformation magnification, 1 = true scale.
    bool autoMagnify = true;   ///< Largest scale ≤ 10 at which the tip moves at most L/10.
    double peakTipDisplacement = 0.0;  ///< Largest |tip displacement| of the current run [m].

    TracesPanelState tracesPanel;
    ProfileEditorState profileEditor;

    std::string csvPath = "traces.csv";
    std::string screenshotPath = "rfem-view.png";
    bool screenshotRequested = false;
    std::string lastMessage;   ///< Result of the last file action, shown in the status bar.

    bool modelPanelScrolls = false;  ///< The model panel's content did not fit it (last frame).
    double frameSeconds = 0.0;       ///< Wall time of the last frame [s].
    double frameSecondsSmooth = 0.0; ///< Exponentially smoothed [s].

    /// Submits editedScene (after checking its profiles) and records why not otherwise.
    void submitEditedScene();
    /// Submits the run that submitEditedScene() held back as large.
    void confirmLargeRun();
    /// Submits the edited scene again at twice the RFEs, keeping the current run to compare.
    void submitRefinedRun();
    /// Copies the worker's new results; on a new run, keeps the current one in `overlays`.
    void pullResults();
};

}  // namespace rfem::view
