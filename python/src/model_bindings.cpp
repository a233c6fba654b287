// rfem.Model: the compiled equations of motion for users' own integrators and for teaching —
// the right-hand side and its Jacobian (usable by scipy.integrate.solve_ivp), the matrices and
// modes at rest, the base motion, and the outputs and poses of a state.
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "numpy_views.hpp"
#include "rfem/analysis.hpp"

namespace rfem::python {
namespace {

struct PyModel {
    std::shared_ptr<const Model> model;

    size_t states() const { return static_cast<size_t>(model->stateSize()); }
    size_t dofs() const { return static_cast<size_t>(model->dofs()); }
};

Eigen::MatrixXd denseJacobian(const Model& model, double t, const std::vector<double>& y) {
    BlockJacobian bj;
    model.stateJacobian(t, y.data(), bj);
    const int n = model.rfeCount();
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(12 * n, 12 * n);
    for (int i = 0; i < n; ++i) {
        J.block<12, 12>(12 * i, 12 * i) = bj.diag[static_cast<size_t>(i)];
        if (i > 0) J.block<12, 12>(12 * i, 12 * (i - 1)) = bj.lower[static_cast<size_t>(i)];
        if (i + 1 < n) J.block<12, 12>(12 * i, 12 * (i + 1)) = bj.upper[static_cast<size_t>(i)];
    }
    return J;
}

}  // namespace

void bindModel(py::module_& m) {
    py::class_<PyModel>(m, "Model", R"(The compiled equations of motion of a scene's link, dy/dt = f(t, y).

State y = [q_1, qdot_1, ..., q_n, qdot_n] (12 per moving RFE): q_i = [x1, x2, x3, phi1, phi2, phi3]
[m, rad] in the axes of the base frame {r}; for the exact variant x is the mass centre's
displacement and phi the rotation vector of the RFE. Every method is thread-safe.

    model = rfem.Model(scene)
    sol = scipy.integrate.solve_ivp(model.rhs, (0, 30), model.initial_state(), method="DOP853",
                                    rtol=1e-10, atol=1e-12, t_eval=numpy.arange(0, 30.001, 0.01))
    U2, U3, theta, U = model.tip_outputs(sol.y[:model.dofs, k]) ... )")
        .def(py::init([](const PyScene& s) { return PyModel{std::make_shared<const Model>(s.scene.model)}; }),
             py::arg("scene"), "Compiles the model of `scene` (its link, variant, base motion, loads, damping).")
        .def_property_readonly("n", [](const PyModel& p) { return p.model->rfeCount(); }, "Moving RFEs.")
        .def_property_readonly("dofs", [](const PyModel& p) { return p.model->dofs(); }, "Generalised coordinates, 6n.")
        .def_property_readonly("state_size", [](const PyModel& p) { return p.model->stateSize(); }, "len(y) = 12n.")
        .def_property_readonly("length", [](const PyModel& p) { return p.model->division().length; }, "Link length L [m].")
        .def_property_readonly("variant", [](const PyModel& p) { return variantName(p.model->variant()); })
        .def("initial_state", [](const PyModel& p) { return toArray(std::vector<double>(p.states(), 0.0)); },
             "y at rest, undeformed (zeros, 12n): where rfem.run starts.")
        .def(
            "rhs",
            [](const PyModel& p, double t, const py::handle& y) {
                const std::vector<double> state = vectorOf(y, p.states(), "rhs: y");
                std::vector<double> ydot(state.size());
                {
                    py::gil_scoped_release release;
                    p.model->stateDerivative(t, state.data(), ydot.data());
                }
                return toArray(ydot);
            },
            py::arg("t"), py::arg("y"), "dy/dt at time t [s] and state y (12n): [qdot_1, qddot_1, ...].")
        .def(
            "jacobian",
            [](const PyModel& p, double t, const py::handle& y, bool sparse) -> py::object {
                const std::vector<double> state = vectorOf(y, p.states(), "jacobian: y");
                const Eigen::MatrixXd J = denseJacobian(*p.model, t, state);
                if (!sparse) return toArray(J);
                return toScipyCsr(J.sparseView());
            },
            py::arg("t"), py::arg("y"), py::arg("sparse") = false,
            "d(rhs)/dy at (t, y), 12n x 12n (block tridiagonal in 12 x 12 blocks): a NumPy array, or a "
            "scipy.sparse.csr_matrix with sparse=True (for solve_ivp's `jac`). Analytic for the paper's "
            "variants, by difference quotients for exact.")
        .def("mass_matrix", [](const PyModel& p) { return toArray(Eigen::MatrixXd(massDiagonal(*p.model).asDiagonal())); },
             "M, 6n x 6n, diagonal [kg, kg m^2].")
        .def("mass_diagonal", [](const PyModel& p) {
                 const Eigen::VectorXd d = massDiagonal(*p.model);
                 return toArray(std::vector<double>(d.data(), d.data() + d.size()));
             },
             "The diagonal of M, 6n [kg, kg m^2].")
        .def(
            "stiffness_matrix",
            [](const PyModel& p, bool sparse) -> py::object {
                const Eigen::SparseMatrix<double> K = stiffnessMatrix(*p.model);
                return sparse ? toScipyCsr(K) : py::object(toArray(Eigen::MatrixXd(K)));
            },
            py::arg("sparse") = false,
            "K, the tangent of the SDE forces at rest, 6n x 6n [N/m, N/rad, N m/m, N m/rad]; a "
            "scipy.sparse.csr_matrix with sparse=True.")
        .def(
            "natural_frequencies",
            [](const PyModel& p, int k) {
                const Eigen::VectorXd omega = naturalModes(*p.model, k).omega;
                return toArray(std::vector<double>(omega.data(), omega.data() + omega.size()));
            },
            py::arg("k"), "The k lowest natural frequencies of the undamped link at rest [rad/s] (n <= 200).")
        .def(
            "mode_shapes", [](const PyModel& p, int k) { return toArray(naturalModes(*p.model, k).shapes); }, py::arg("k"),
            "The k lowest mode shapes, 6n x k, mass-normalised (shapes.T @ M @ shapes = I) (n <= 200).")
        .def(
            "base_pose",
            [](const PyModel& p, double t) {
                const BasePose b = p.model->basePose(t);
                return py::make_tuple(toArray(Eigen::MatrixXd(b.A0)), toArray(Eigen::MatrixXd(b.A0dot)),
                                      toArray(Eigen::MatrixXd(b.A0ddot)));
            },
            py::arg("t"), "(A0, A0dot, A0ddot) at t [s]: the 4 x 4 pose of the base frame {r} in {0} [-, m] and its "
                          "first and second time derivatives [1/s, m/s], [1/s^2, m/s^2].")
        .def(
            "tip_outputs",
            [](const PyModel& p, const py::handle& q) {
                const std::vector<double> coords = vectorOf(q, p.dofs(), "tip_outputs: q");
                const TipDisplacement tip = p.model->tipDisplacement(coords.data());
                return py::make_tuple(tip.U2, tip.U3, tip.theta, tip.U);
            },
            py::arg("q"), "(U2, U3, theta, U) for coordinates q (6n), exactly as the CSV and Result report them [m, rad].")
        .def(
            "energies",
            [](const PyModel& p, double t, const py::handle& y) {
                const std::vector<double> state = vectorOf(y, p.states(), "energies: y");
                const Energies e = p.model->energies(t, state.data());
                return py::make_tuple(e.kinetic, e.elastic);
            },
            py::arg("t"), py::arg("y"), "(kinetic, elastic) energy at (t, y) [J], as the CSV reports them.")
        .def(
            "element_poses",
            [](const PyModel& p, double t, const py::handle& q) {
                const std::vector<double> coords = vectorOf(q, p.dofs(), "element_poses: q");
                const int n = p.model->rfeCount();
                py::array_t<double> out({static_cast<py::ssize_t>(n + 1), py::ssize_t{4}, py::ssize_t{4}});
                auto view = out.mutable_unchecked<3>();
                for (int i = 0; i <= n; ++i) {
                    const Eigen::Matrix4d T = p.model->elementPose(t, i, coords.data());
                    for (int r = 0; r < 4; ++r)
                        for (int c = 0; c < 4; ++c) view(i, r, c) = T(r, c);
                }
                return out;
            },
            py::arg("t"), py::arg("q"),
            "The 4 x 4 poses in {0} of RFEs 0..n (RFE 0 clamped to the base) for coordinates q (6n) at t, "
            "shape (n+1, 4, 4) [-, m]: for drawings of your own.")
        .def("__repr__", [](const PyModel& p) {
            return "<rfem.Model n=" + std::to_string(p.model->rfeCount()) + " variant=" + variantName(p.model->variant()) + ">";
        });
}

}  // namespace rfem::python
