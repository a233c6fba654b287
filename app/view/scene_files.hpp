// The viewer's file outputs, all written atomically (app/atomic_file.hpp).
#pragma once

#include <string>

#include "rfem/scene.hpp"
#include "view/solver_handoff.hpp"

namespace rfem::view {

/// Writes `scene` as TOML (sceneToToml) to `path`. Throws std::runtime_error naming the path.
void writeSceneFile(const std::string& path, const Scene& scene);

/// The results as a RunResult for studies::traceCsv (states are not included).
RunResult toRunResult(const ResultsView& results);

/// Writes the current GL framebuffer (width×height pixels, the whole window including the UI)
/// as a PNG to `path`. Needs a current GL context. Throws std::runtime_error on failure.
void writeFramebufferPng(const std::string& path, int width, int height);

}  // namespace rfem::view
