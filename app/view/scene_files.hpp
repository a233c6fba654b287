// The viewer's file outputs, all written atomically (app/atomic_file.hpp).
#pragma once

#include <string>

#include "render/png_text.hpp"
#include "rfem/scene.hpp"
#include "rfem/studies/provenance.hpp"
#include "view/solver_handoff.hpp"

namespace rfem::view {

/// Writes `scene` as TOML (sceneToToml) to `path`. Throws std::runtime_error naming the path.
void writeSceneFile(const std::string& path, const Scene& scene);

/// The results as a RunResult for studies::traceCsv (states are not included).
RunResult toRunResult(const ResultsView& results);

/// Writes the current GL framebuffer (width×height pixels, the whole window including the UI)
/// as a PNG to `path`, with `text` chunks. Needs a current GL context. Throws std::runtime_error on failure.
void writeFramebufferPng(const std::string& path, int width, int height, const render::PngText& text = {});

/// The provenance of the viewer's outputs: the scene file it was opened from (path, hash) and
/// the settings of the run shown, the viewer's edits included (its `--set` overrides among them).
studies::Provenance viewerProvenance(const std::string& scenePath, const ResultsView& results);

}  // namespace rfem::view
