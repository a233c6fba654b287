// The Python module `rfem`: the solver of flexible manipulator links by the Rigid Finite
// Element Method, with NumPy arrays.
#include "bindings.hpp"

namespace {

// NumPy, which the arrays need: Debian's python3-numpy lives in /usr/lib/python3/dist-packages,
// which another interpreter of the same version (a pyenv one earlier on PATH) does not search;
// the module's ABI tag already ties it to this version, so that NumPy fits it.
void importNumpy() {
    namespace py = pybind11;
    try {
        py::module_::import("numpy");
        return;
    } catch (const py::error_already_set&) {
    }
    const char* debian = "/usr/lib/python3/dist-packages";
    py::module_::import("sys").attr("path").attr("append")(debian);
    try {
        py::module_::import("numpy");
    } catch (const py::error_already_set&) {
        throw py::import_error("rfem needs NumPy (Debian: apt install python3-numpy)");
    }
}

}  // namespace

PYBIND11_MODULE(rfem, m) {
    m.doc() = R"(rfem: dynamics of flexible manipulator links by the Rigid Finite Element Method.

A link (a beam of segments) is cut into rigid finite elements joined by spring-damping elements;
its base moves with a prescribed Denavit-Hartenberg chain. SI units throughout: m, rad, s, kg, N.

    import rfem
    scene = rfem.load("scenes/spinup.toml")        # or rfem.Scene.from_toml(text)
    scene.set("beam.n", 12)                        # any dotted key, as `rfem run --set`
    r = rfem.run(scene)                            # r.t, r.U2, r.U3, r.theta, r.U [s, m, rad]
    model = rfem.Model(scene)                      # rhs(t, y), jacobian(t, y), modes, ...

The state is y = [q_1, qdot_1, q_2, qdot_2, ...], 12 values per moving RFE i = 1..n:
q_i = [x1, x2, x3, phi1, phi2, phi3] (translation [m] and rotation [rad] of RFE i from its
undeformed pose, in the axes of the base frame {r}), qdot_i their rates [m/s, rad/s].)";
    importNumpy();
    rfem::python::bindScenes(m);
    rfem::python::bindRuns(m);
    rfem::python::bindModel(m);
    m.attr("__version__") = "0.1.0";
}
