// rfem.Scene, rfem.load and rfem.SceneError: the same loader, overrides and messages as the
// command line (`--set`).
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "bindings.hpp"

namespace rfem::python {
namespace {

// A Python value as the TOML text of an override's value (strings quoted, lists, inline tables).
std::string tomlValue(const py::handle& v) {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
    if (py::isinstance<py::float_>(v)) {
        const double d = v.cast<double>();
        if (std::isnan(d)) return "nan";
        if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
        return py::repr(v).cast<std::string>();  // the shortest text that reads back exactly
    }
    if (py::isinstance<py::str>(v)) {
        std::string out = "\"";
        for (char c : v.cast<std::string>()) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        return out + "\"";
    }
    if (py::isinstance<py::dict>(v)) {
        std::string out = "{";
        for (auto item : v.cast<py::dict>())
            out += (out.size() > 1 ? ", " : "") + py::str(item.first).cast<std::string>() + " = " + tomlValue(item.second);
        return out + "}";
    }
    if (py::isinstance<py::sequence>(v) || py::hasattr(v, "tolist")) {
        const py::object list = py::hasattr(v, "tolist") ? v.attr("tolist")() : py::reinterpret_borrow<py::object>(v);
        std::string out = "[";
        for (auto e : list) out += (out.size() > 1 ? ", " : "") + tomlValue(e);
        return out + "]";
    }
    if (py::hasattr(v, "__float__")) return tomlValue(py::float_(py::reinterpret_borrow<py::object>(v)));  // NumPy scalars
    throw py::type_error("cannot set a scene key to a " + py::str(v.get_type()).cast<std::string>());
}

PyScene withOverrides(const PyScene& s, const std::vector<std::string>& overrides) {
    std::vector<std::string> all = s.overrides;
    all.insert(all.end(), overrides.begin(), overrides.end());
    return {parseScene(sceneToToml(s.scene), s.source, overrides), s.source, all};
}

std::vector<std::string> overridesOf(const py::dict& values) {
    std::vector<std::string> out;
    for (auto item : values) out.push_back(py::str(item.first).cast<std::string>() + "=" + tomlValue(item.second));
    return out;
}

}  // namespace

void bindScenes(py::module_& m) {
    // rfem.SceneError(ValueError) with .file, .line, .column, .key
    static py::exception<SceneError> sceneError(m, "SceneError", PyExc_ValueError);
    sceneError.doc() = "A scene that cannot be used: str(e) is 'file:line:column: key: value = ...: what is valid'.\n"
                       "Attributes: file (str), line and column (int, 1-based; 0 for a key set by an override), "
                       "key (dotted path, e.g. 'beam.segments[0].E').";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const SceneError& e) {
            py::object error = py::handle(sceneError.ptr())(e.what());  // an instance, to carry attributes
            error.attr("file") = e.file();
            error.attr("line") = e.line();
            error.attr("column") = e.column();
            error.attr("key") = e.key();
            PyErr_SetObject(sceneError.ptr(), error.ptr());
        }
    });

    py::class_<PyScene>(m, "Scene", "A scene: the link, its base motion, the solver settings and the time grid.")
        .def_static(
            "from_toml", [](const std::string& text, const std::string& source) { return PyScene{parseScene(text, source), source, {}}; },
            py::arg("text"), py::arg("source") = "<string>",
            "Reads a scene from TOML text (the format of scene files); `source` names it in messages. "
            "Raises SceneError.")
        .def(
            "set",
            [](PyScene& s, const std::string& key, const py::object& value) {
                s = withOverrides(s, {key + "=" + tomlValue(value)});
            },
            py::arg("key"), py::arg("value"),
            "Sets one key by its dotted path as `rfem run --set` does, e.g. set('beam.n', 12), "
            "set('base.joints[1].profile.duration', 20.0), set('model.variant', 'exact'); the scene is "
            "validated again. Raises SceneError (the scene is then unchanged).")
        .def(
            "with_overrides", [](const PyScene& s, const py::dict& values) { return withOverrides(s, overridesOf(values)); },
            py::arg("values"), "A copy with the keys of `values` ({'dotted.key': value}) set. Raises SceneError.")
        .def("to_toml", [](const PyScene& s) { return sceneToToml(s.scene); },
             "The scene as TOML text; Scene.from_toml reads it back to the same scene.")
        .def("copy", [](const PyScene& s) { return s; }, "An independent copy.")
        .def_property_readonly("title", [](const PyScene& s) { return s.scene.title; }, "One line shown by the tools.")
        .def_property_readonly("source", [](const PyScene& s) { return s.source; }, "The file it came from, or '<string>'.")
        .def_property_readonly("n", [](const PyScene& s) { return s.scene.model.n; }, "Number of moving RFEs (beam.n).")
        .def_property_readonly("variant", [](const PyScene& s) { return variantName(s.scene.model.variant); },
                               "model.variant, e.g. 'nonlinear'.")
        .def_property_readonly("method", [](const PyScene& s) { return methodName(s.scene.solver.method); },
                               "solver.method, e.g. 'gauss6'.")
        .def_property_readonly("end_time", [](const PyScene& s) { return s.scene.time.end; }, "time.end [s].")
        .def_property_readonly("output_dt", [](const PyScene& s) { return s.scene.time.outputInterval; },
                               "time.output_dt [s].")
        .def_property_readonly(
            "length", [](const PyScene& s) {
                double L = 0.0;
                for (const Segment& g : s.scene.model.segments) L += g.length;
                return L;
            },
            "Link length L [m].")
        .def("__repr__", [](const PyScene& s) {
            std::ostringstream out;
            out << "<rfem.Scene '" << s.scene.title << "' n=" << s.scene.model.n << " variant="
                << variantName(s.scene.model.variant) << " method=" << methodName(s.scene.solver.method)
                << " end=" << s.scene.time.end << " s>";
            return out.str();
        });

    m.def(
        "load",
        [](const std::string& path, const py::object& overrides) {
            std::vector<std::string> list;
            if (!overrides.is_none()) list = overridesOf(overrides.cast<py::dict>());
            return PyScene{loadScene(path, list), path, list};
        },
        py::arg("path"), py::arg("overrides") = py::none(),
        "Reads and validates a scene file; `overrides` is a dict {'dotted.key': value} applied as `--set`. "
        "Raises SceneError with the file, line, column and key of the problem.");
}

}  // namespace rfem::python
