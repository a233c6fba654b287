// rfem.run and rfem.run_many: whole runs on native threads with the GIL released, cancellable
// (Ctrl-C or a CancelToken), returning NumPy traces.
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "bindings.hpp"
#include "numpy_views.hpp"
#include "rfem/preflight.hpp"
#include "rfem/studies/provenance.hpp"
#include "rfem/studies/trace_csv.hpp"

namespace rfem::python {
namespace {

/// A flag another thread sets to stop a run; runs poll it once per output interval.
struct CancelToken {
    std::shared_ptr<std::atomic<bool>> flag = std::make_shared<std::atomic<bool>>(false);
};

/// One finished (or stopped) run and the scene it ran.
// The provenance lines of the CSV that Result.to_csv writes for a run of `scene`.
std::string csvCommentsOf(const PyScene& scene) {
    const std::string file = scene.source == "<string>" ? "" : scene.source;
    return studies::csvComments(studies::provenanceOf(file, scene.overrides, scene.scene));
}

struct PyResult {
    PyScene scene;
    RunResult run;
    bool keptStates = false;

    template <class F>
    py::array_t<double> column(F value) const {
        py::array_t<double> out(static_cast<py::ssize_t>(run.samples.size()));
        double* d = out.mutable_data();
        for (const Sample& s : run.samples) *d++ = value(s);
        return out;
    }
    // q (offset 0) or q̇ (offset 6) of every sample: samples × 6n
    py::array_t<double> coordinates(int offset) const {
        if (!keptStates) throw py::value_error("the states were not kept: run(scene, keep_states=True)");
        const size_t dofs = 6 * static_cast<size_t>(scene.scene.model.n);
        py::array_t<double> out({static_cast<py::ssize_t>(run.samples.size()), static_cast<py::ssize_t>(dofs)});
        double* d = out.mutable_data();
        for (const Sample& s : run.samples)
            for (size_t k = 0; k < dofs; ++k) *d++ = s.y[12 * (k / 6) + static_cast<size_t>(offset) + k % 6];
        return out;
    }
};

// The pre-flight check of run(scene) with its samples kept (preflight.hpp), on this machine.
PreflightReport preflightOf(const PyScene& scene, bool keepStates) {
    const Scene& s = scene.scene;
    PreflightRequest request;
    request.bytesPerKeptSample = sampleBytes(s.model.n, keepStates);
    return preflight(s.model, s.solver, s.time, request);
}

RunControl controlFor(bool keepStates, const std::atomic<bool>* cancel) {
    RunControl control;
    control.keepStates = keepStates;
    control.cancel = cancel;
    return control;
}

// Integrates on a worker thread while this one waits without the GIL, waking every 20 ms to
// let Python handle signals: Ctrl-C cancels the run, which keeps its samples; the
// KeyboardInterrupt is raised after, with the partial result as its `result` attribute.
PyResult runInterruptibly(const PyScene& scene, bool keepStates, bool progress, const CancelToken* token) {
    auto flag = token ? token->flag : std::make_shared<std::atomic<bool>>(false);
    PyResult out{scene, {}, keepStates};
    std::exception_ptr failure;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    const Scene& s = scene.scene;
    std::thread worker([&] {
        try {
            const Model model(s.model);
            RunControl control = controlFor(keepStates, flag.get());
            double shown = -1.0;
            if (progress)
                control.onSample = [&](const Sample& sample) {
                    const double fraction = s.time.end > 0 ? sample.t / s.time.end : 1.0;
                    if (fraction - shown >= 0.01 || fraction >= 1.0) {
                        shown = fraction;
                        std::fprintf(stderr, "\rrfem: t = %.4g of %.4g s (%3.0f %%)", sample.t, s.time.end, 100 * fraction);
                    }
                };
            out.run = integrate(model, s.solver, s.time, control);
            if (progress) std::fprintf(stderr, "\n");
        } catch (...) {
            failure = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mutex);
        done = true;
        finished.notify_all();
    });
    bool interrupted = false;
    for (;;) {
        {
            py::gil_scoped_release release;
            std::unique_lock<std::mutex> lock(mutex);
            if (finished.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) break;
        }
        if (PyErr_CheckSignals() != 0) {  // the handler raised (KeyboardInterrupt): stop the run
            interrupted = true;
            flag->store(true);
            break;
        }
    }
    {
        py::gil_scoped_release release;
        worker.join();
    }
    if (failure) std::rethrow_exception(failure);
    if (interrupted) {
        py::error_already_set pending;  // the KeyboardInterrupt
        pending.value().attr("result") = py::cast(out);
        throw pending;
    }
    return out;
}

std::vector<PyResult> runMany(const std::vector<PyScene>& scenes, int jobs, bool keepStates) {
    std::vector<PyResult> results(scenes.size());
    std::vector<std::exception_ptr> failures(scenes.size());
    std::atomic<size_t> next{0};
    const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(scenes.size())));
    {
        py::gil_scoped_release release;  // the runs never touch Python objects
        std::vector<std::thread> pool;
        for (int w = 0; w < workers; ++w)
            pool.emplace_back([&] {
                for (size_t k; (k = next++) < scenes.size();) {
                    try {
                        results[k] = {scenes[k], {}, keepStates};
                        results[k].run = integrate(Model(scenes[k].scene.model), scenes[k].scene.solver,
                                                   scenes[k].scene.time, controlFor(keepStates, nullptr));
                    } catch (...) {
                        failures[k] = std::current_exception();
                    }
                }
            });
        for (std::thread& t : pool) t.join();
    }
    for (const std::exception_ptr& f : failures)
        if (f) std::rethrow_exception(f);
    return results;
}

}  // namespace

void bindRuns(py::module_& m) {
    static py::exception<std::runtime_error> runError(m, "RunError", PyExc_RuntimeError);
    runError.doc() = "A run that did not reach its end (with check=True): its `result` attribute holds the partial result.";

    py::class_<CancelToken>(m, "CancelToken", "Stops a run from another thread: pass it as run(..., cancel=token).")
        .def(py::init<>())
        .def("cancel", [](CancelToken& t) { t.flag->store(true); }, "Asks the run to stop at its next output.")
        .def_property_readonly("cancelled", [](const CancelToken& t) { return t.flag->load(); });

    py::class_<RunStats>(m, "RunStats", "Counters of one run.")
        .def_readonly("steps", &RunStats::steps, "Accepted steps.")
        .def_readonly("rejected_steps", &RunStats::rejectedSteps, "Error-test and convergence failures.")
        .def_readonly("rhs_evaluations", &RunStats::rhsEvaluations, "Right-hand-side evaluations.")
        .def_readonly("jacobian_evaluations", &RunStats::jacobianEvaluations, "Jacobian evaluations.")
        .def_readonly("newton_iterations", &RunStats::newtonIterations, "Newton iterations of implicit methods.")
        .def_readonly("cpu_seconds", &RunStats::cpuSeconds, "CPU time of the integration [s].")
        .def_readonly("last_step_size", &RunStats::lastStepSize, "Last step size [s].")
        .def("__repr__", [](const RunStats& s) {
            return "<rfem.RunStats steps=" + std::to_string(s.steps) + " rhs=" + std::to_string(s.rhsEvaluations) +
                   " jacobians=" + std::to_string(s.jacobianEvaluations) + " cpu=" + std::to_string(s.cpuSeconds) + " s>";
        });

    py::class_<PyResult>(m, "Result",
                         "The traces of a run, one value per output time (every time.output_dt), as NumPy arrays. "
                         "A run that diverged or failed holds the samples up to its last good output.")
        .def_property_readonly("t", [](const PyResult& r) { return r.column([](const Sample& s) { return s.t; }); },
                               "Output times [s].")
        .def_property_readonly("U2", [](const PyResult& r) { return r.column([](const Sample& s) { return s.tip.U2; }); },
                               "Tip deflection U2 = -u1 [m].")
        .def_property_readonly("U3", [](const PyResult& r) { return r.column([](const Sample& s) { return s.tip.U3; }); },
                               "Tip deflection U3 = -u2 [m].")
        .def_property_readonly("theta", [](const PyResult& r) { return r.column([](const Sample& s) { return s.tip.theta; }); },
                               "Tip twist theta [rad].")
        .def_property_readonly("U", [](const PyResult& r) { return r.column([](const Sample& s) { return s.tip.U; }); },
                               "Longitudinal tip displacement U = u3 [m].")
        .def_property_readonly("kinetic", [](const PyResult& r) { return r.column([](const Sample& s) { return s.energy.kinetic; }); },
                               "Kinetic energy of the link in the inertial frame [J].")
        .def_property_readonly("elastic", [](const PyResult& r) { return r.column([](const Sample& s) { return s.energy.elastic; }); },
                               "Strain energy of the SDEs [J].")
        .def_property_readonly("q", [](const PyResult& r) { return r.coordinates(0); },
                               "Coordinates at the outputs, samples x 6n [m, rad] (run with keep_states=True).")
        .def_property_readonly("qdot", [](const PyResult& r) { return r.coordinates(6); },
                               "Their rates, samples x 6n [m/s, rad/s] (run with keep_states=True).")
        .def_property_readonly("status", [](const PyResult& r) { return statusName(r.run.status); },
                               "'ok', 'diverged', 'failed', 'cancelled' or 'invalid'.")
        .def_property_readonly("ok", [](const PyResult& r) { return r.run.status == RunStatus::Ok; })
        .def_property_readonly("message", [](const PyResult& r) { return r.run.message; },
                               "For any status but ok: what happened, where, and the likely cause.")
        .def_property_readonly("cause", [](const PyResult& r) { return causeName(r.run.cause); })
        .def_property_readonly("method", [](const PyResult& r) { return methodName(r.run.method); })
        .def_property_readonly("stats", [](const PyResult& r) { return r.run.stats; }, "Counters (RunStats).")
        .def_property_readonly("scene", [](const PyResult& r) { return r.scene; }, "The scene that ran.")
        .def(
            "to_csv",
            [](const PyResult& r, const std::string& path) {
                studies::writeFileAtomically(path, studies::traceCsv(r.run, csvCommentsOf(r.scene)));
            },
            py::arg("path"),
            "Writes the traces to `path` exactly as `rfem run -o` does (the same bytes: '# ' provenance lines, "
            "the header, the rows; a run that stopped early ends with a '# status:' line; pandas reads it with "
            "comment='#'). Written to a temporary and renamed: never half a file.")
        .def(
            "to_pandas",
            [](const PyResult& r) {
                const py::object pandas = py::module_::import("pandas");
                py::dict columns;
                for (const char* name : {"t", "U2", "U3", "theta", "U", "kinetic", "elastic"})
                    columns[name] = py::cast(r).attr(name);
                return pandas.attr("DataFrame")(columns);
            },
            "The traces as a pandas.DataFrame (columns t, U2, U3, theta, U, kinetic, elastic); needs pandas.")
        .def("__len__", [](const PyResult& r) { return r.run.samples.size(); })
        .def("__repr__", [](const PyResult& r) {
            return "<rfem.Result " + statusName(r.run.status) + ", " + std::to_string(r.run.samples.size()) + " samples, " +
                   methodName(r.run.method) + ">";
        });

    m.def(
        "estimate",
        [](const PyScene& scene, bool keepStates) {
            const Scene& s = scene.scene;
            const PreflightReport report = preflightOf(scene, keepStates);
            py::dict out;
            out["rows"] = report.estimate.outputRows;
            PreflightRequest csv;
            csv.csvPath = "-";
            csv.csvCommentBytes = static_cast<double>(csvCommentsOf(scene).size());
            out["csv_bytes"] = estimateRun(s.model, s.solver, s.time, csv).csvBytes;
            out["steps"] = report.estimate.steps;
            out["step_size"] = report.estimate.stepSize;
            out["memory_bytes"] = report.estimate.memoryBytes();
            std::vector<std::string> refusals, warnings;
            for (const PreflightFinding& f : report.refusals) refusals.push_back(f.key + ": " + f.message);
            for (const PreflightFinding& f : report.warnings) warnings.push_back(f.key + ": " + f.message);
            out["refusals"] = refusals;
            out["warnings"] = warnings;
            return out;
        },
        py::arg("scene"), py::kw_only(), py::arg("keep_states") = false,
        "The pre-flight estimate of run(scene), as `rfem run --dry-run` prints it: a dict with rows (output "
        "samples), csv_bytes (of to_csv) [B], steps (0: adaptive, not known before the run), step_size [s], "
        "memory_bytes (the run and its kept samples) [B], and the refusals and warnings on this machine.");

    m.def(
        "run",
        [](const PyScene& scene, bool progress, bool keepStates, const CancelToken* cancel, bool check, bool force) {
            // the same pre-flight check as the command line: a run beyond the memory is refused
            const PreflightReport report = preflightOf(scene, keepStates);
            if (!report.refusals.empty() && !force)
                throw py::value_error(report.refusals.front().key + ": " + report.refusals.front().message +
                                      " (run(..., force=True) tries anyway)");
            PyResult r = runInterruptibly(scene, keepStates, progress, cancel);
            if (check && r.run.status != RunStatus::Ok) {
                py::object error = py::handle(runError.ptr())(statusName(r.run.status) + ": " + r.run.message);
                error.attr("result") = py::cast(r);
                PyErr_SetObject(runError.ptr(), error.ptr());
                throw py::error_already_set();
            }
            return r;
        },
        py::arg("scene"), py::kw_only(), py::arg("progress") = false, py::arg("keep_states") = false,
        py::arg("cancel") = nullptr, py::arg("check") = false, py::arg("force") = false,
        R"(Integrates `scene` from rest over [0, time.end] and returns a Result.

Returns a Result whose arrays hold one value per output time (every time.output_dt): t [s],
U2, U3 [m] (tip deflections), theta [rad] (tip twist), U [m] (longitudinal), kinetic and elastic
[J], and with keep_states q [m, rad] and qdot [m/s, rad/s] (samples x 6n).

scene:       an rfem.Scene (rfem.load or Scene.from_toml).
progress:    print the simulated time to stderr as the run goes.
keep_states: keep the full coordinates: Result.q and Result.qdot (samples x 6n) [m, rad, m/s, rad/s].
cancel:      an rfem.CancelToken; token.cancel() from another thread stops the run at its next
             output (status 'cancelled', samples so far kept).
check:       raise rfem.RunError (with the partial result as .result) when the run does not reach
             its end; by default a diverged or failed run returns its traces up to the failure
             with .status and .message, as the command line does.
force:       run even when the pre-flight estimate (rfem.estimate) says the run and its samples
             exceed the machine's memory; without it such a run raises ValueError before it starts.

The GIL is released while it integrates. Ctrl-C stops the run; the KeyboardInterrupt raised then
carries the partial result as its `result` attribute.)");

    m.def(
        "run_many",
        [](const std::vector<PyScene>& scenes, const py::object& jobs, bool keepStates) {
            const int threads = jobs.is_none() ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))
                                               : jobs.cast<int>();
            if (threads < 1) throw py::value_error("jobs must be >= 1");
            for (size_t k = 0; k < scenes.size(); ++k) {  // the pre-flight check of each, before any runs
                const PreflightReport report = preflightOf(scenes[k], keepStates);
                if (!report.refusals.empty())
                    throw py::value_error("scenes[" + std::to_string(k) + "]: " + report.refusals.front().key + ": " +
                                          report.refusals.front().message);
            }
            return runMany(scenes, threads, keepStates);
        },
        py::arg("scenes"), py::kw_only(), py::arg("jobs") = py::none(), py::arg("keep_states") = false,
        "Runs every scene on native threads, `jobs` at a time (default: one per core), without the GIL; "
        "returns their Results in the order of `scenes`.");
}

}  // namespace rfem::python
