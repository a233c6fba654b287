// Scenes: maneuvers as TOML files (format in README.md). One loader serves the CLI, the viewer,
// the benchmarks and the tests; every key is validated and errors name file, line, column and key.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "rfem/integrators.hpp"
#include "rfem/model.hpp"

namespace rfem {

/// Everything a scene file defines.
struct Scene {
    std::string title;          ///< One line shown by the tools.
    ModelDefinition model;
    SolverOptions solver;
    TimeGrid time;
};

/// A scene that cannot be used. what() reads "file:line:column: key: value = …: what is valid";
/// for a key set by an override, "file (--set key): key: value = …: what is valid" (no line).
class SceneError : public std::runtime_error {
public:
    SceneError(std::string file, int line, int column, std::string key, const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }      ///< 1-based; 0 when the key came from an override.
    int column() const { return column_; }
    const std::string& key() const { return key_; }  ///< Dotted key path, e.g. "beam.segments[0].E".

private:
    std::string file_;
    int line_, column_;
    std::string key_;
};

/// Reads and validates a scene file, then applies overrides "dotted.key=value" (the value is
/// parsed as TOML, or taken as a string if it does not parse). Throws SceneError.
Scene loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

/// As loadScene, from text; `sourceName` is used in error messages.
Scene parseScene(const std::string& text, const std::string& sourceName,
                 const std::vector<std::string>& overrides = {});

/// The scene as TOML text that parseScene reads back to an identical Scene.
std::string sceneToToml(const Scene& scene);

}  // namespace rfem
