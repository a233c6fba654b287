// The parts of the Python module `rfem`, each binding one concept (module.cpp wires them).
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "rfem/scene.hpp"

namespace rfem::python {

namespace py = pybind11;

/// rfem.Scene, rfem.load, rfem.SceneError (scene_bindings.cpp).
void bindScenes(py::module_& m);
/// rfem.Result, rfem.CancelToken, rfem.run, rfem.run_many (run_bindings.cpp).
void bindRuns(py::module_& m);
/// rfem.Model (model_bindings.cpp).
void bindModel(py::module_& m);

/// A scene as Python holds it: the scene and the name its messages use.
struct PyScene {
    Scene scene;
    std::string source;  ///< File path or "<string>".
    std::vector<std::string> overrides;  ///< "key=value" applied since it was read: the provenance of its outputs.
};

}  // namespace rfem::python
