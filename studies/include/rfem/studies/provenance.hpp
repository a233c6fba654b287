// Provenance: how an output was made. Every CSV the tools write starts with it as `# ` comment
// lines (pandas: read_csv(path, comment='#')), every PNG carries it in tEXt chunks and the
// charts in a caption: the program's version, the scene file's path and SHA-256 (of its bytes,
// as `sha256sum` prints it), the `--set` overrides, and the effective settings of the run, every
// key of the scene after the overrides, one `key = value` per line in the `--set` syntax.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rfem/scene.hpp"

namespace rfem::studies {

struct Provenance {
    std::string program;                 ///< "rfem 0.1.0"
    std::string scenePath;               ///< As given; "" for a scene made in memory.
    std::string sceneSha256;             ///< Hex SHA-256 of the file's bytes; "" when none was read.
    std::vector<std::string> overrides;  ///< "beam.n = 12", in the order given.
    std::vector<std::string> settings;   ///< "beam.n = 12", "solver.method = \"gauss6\"", … (all keys).
};

/// "rfem 0.1.0": the version of this build (CMake's project version).
std::string programVersion();

/// The provenance of a run of `effective`, loaded from `scenePath` (read again here to hash it;
/// "" or an unreadable file leaves the hash empty) with the `--set` overrides "key=value".
Provenance provenanceOf(const std::string& scenePath, const std::vector<std::string>& overrides,
                        const Scene& effective);

/// "key=value" or "key = value" → "key = value" (spaces around the first '=' normalised).
std::string normalizedOverride(const std::string& assignment);

/// Every key of the scene as `dotted.key = value` lines (the `--set` syntax; sceneToToml's values).
std::vector<std::string> flattenedSettings(const Scene& scene);

/// The comment lines that start a CSV, each "# …\n":
///   # rfem 0.1.0
///   # scene: scenes/spinup.toml
///   # scene sha256: 5f3c…
///   # overrides: beam.n = 12; solver.dt = 0.01          ("none" without)
///   # setting: title = "…"  … one per key
std::string csvComments(const Provenance& provenance);

/// The same as PNG tEXt (keyword, text) pairs: "Software", "rfem:scene", "rfem:scene-sha256",
/// "rfem:overrides", "rfem:settings" (the settings one per line).
std::vector<std::pair<std::string, std::string>> pngText(const Provenance& provenance);

/// One short ASCII line for a chart's caption, with the scene file's name (not its path):
/// "rfem 0.1.0 | spinup.toml (sha256 5f3c1a2b9d0e) | beam.n = 12" (or "no overrides").
std::string caption(const Provenance& provenance);

}  // namespace rfem::studies
