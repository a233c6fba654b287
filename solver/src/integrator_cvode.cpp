// SUNDIALS CVODE: variable-order BDF with Newton iteration. With the analytic Jacobian the
// Newton systems are solved by a matrix-embedded linear solver of ours that uses the
// structure of the equations (newton_system.hpp); with "difference" CVODE's band solver and
// banded difference quotients (bandwidths of Model: 17 above, 23 below the diagonal).
// Every SUNDIALS call is checked; handles are owned by RAII wrappers.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <cmath>
#include <memory>
#include <string>

#include "structured_linear_solver.hpp"
#include "stepper.hpp"
#include "sundials_handles.hpp"

namespace rfem {
namespace {

constexpr const char* kCvodeMethod = "cvode-bdf";
void checkCvode(int flag, const char* function) { sundials::check(flag, kCvodeMethod, function); }
template <class T>
T* checkCvodeHandle(T* handle, const char* function) { return sundials::checkHandle(handle, kCvodeMethod, function); }

struct CvodeDeleter { void operator()(void* mem) const { CVodeFree(&mem); } };

class CvodeBdfStepper final : public Stepper {
public:
    CvodeBdfStepper(const Model& model, const SolverOptions& options, const double* y0)
        : model_(model) {
        const sunindextype N = model.stateSize();
        SUNContext ctx = nullptr;
        checkCvode(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
        context_.reset(ctx);
        y_.reset(checkCvodeHandle(N_VNew_Serial(N, ctx), "N_VNew_Serial"));
        std::copy(y0, y0 + N, N_VGetArrayPointer(y_.get()));
        memory_.reset(checkCvodeHandle(CVodeCreate(CV_BDF, ctx), "CVodeCreate"));
        void* mem = memory_.get();
        checkCvode(CVodeSetErrHandlerFn(mem, &CvodeBdfStepper::recordError, this), "CVodeSetErrHandlerFn");
        checkCvode(CVodeInit(mem, &CvodeBdfStepper::rhs, 0.0, y_.get()), "CVodeInit");
        checkCvode(CVodeSetUserData(mem, this), "CVodeSetUserData");
        checkCvode(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances");
        checkCvode(CVodeSetMaxNumSteps(mem, std::max(1L, options.maxSteps)), "CVodeSetMaxNumSteps");
        checkCvode(CVodeSetMaxOrd(mem, options.maxOrder), "CVodeSetMaxOrd");
        if (options.jacobian == JacobianKind::Analytic) {
            IntegratorProbe probe;
            probe.gamma = [mem](double& g) { return CVodeGetCurrentGamma(mem, &g); };
            probe.time = [mem](double& t) { return CVodeGetCurrentTime(mem, &t); };
            probe.state = [mem](N_Vector& y) { return CVodeGetCurrentState(mem, &y); };
            probe.steps = [mem](long& n) { return CVodeGetNumSteps(mem, &n); };
            probe.convergenceFailures = [mem](long& n) { return CVodeGetNumNonlinSolvConvFails(mem, &n); };
            structured_ = std::make_unique<StructuredLinearSolver>(model, probe);
            solver_.reset(checkCvodeHandle(structured_->create(ctx), "SUNLinSolNewEmpty"));
            checkCvode(CVodeSetLinearSolver(mem, solver_.get(), nullptr), "CVodeSetLinearSolver");
        } else {
            matrix_.reset(checkCvodeHandle(SUNBandMatrix(N, Model::kUpperBandwidth, Model::kLowerBandwidth, ctx), "SUNBandMatrix"));
            solver_.reset(checkCvodeHandle(SUNLinSol_Band(y_.get(), matrix_.get(), ctx), "SUNLinSol_Band"));
            checkCvode(CVodeSetLinearSolver(mem, solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
        }
    }

    void advanceTo(double tout, double* y) override {
        double t = 0.0;
        const int flag = CVode(memory_.get(), tout, y_.get(), &t, CV_NORMAL);
        if (flag < 0) throw StepperFailure("cvode-bdf: " + lastError_, t);
        const double* yv = N_VGetArrayPointer(y_.get());
        std::copy(yv, yv + model_.stateSize(), y);
    }

    void restartFrom(double t, const double* y) override {
        totals_.beforeRestart(counters());
        std::copy(y, y + model_.stateSize(), N_VGetArrayPointer(y_.get()));
        checkCvode(CVodeReInit(memory_.get(), t, y_.get()), "CVodeReInit");
    }

    RunStats stats() const override {
        return totals_.total(counters(), structured_ ? structured_->jacobianEvaluations() : 0);
    }

private:
    // the counters of SUNDIALS since the last (re-)initialisation
    RunStats counters() const {
        void* mem = memory_.get();
        long steps = 0, rhs = 0, lsRhs = 0, jac = 0, newton = 0, errFails = 0, convFails = 0;
        double last = 0.0;
        CVodeGetNumSteps(mem, &steps);
        CVodeGetNumRhsEvals(mem, &rhs);
        CVodeGetNumLinRhsEvals(mem, &lsRhs);
        CVodeGetNumJacEvals(mem, &jac);
        CVodeGetNumNonlinSolvIters(mem, &newton);
        CVodeGetNumErrTestFails(mem, &errFails);
        CVodeGetNumNonlinSolvConvFails(mem, &convFails);
        CVodeGetLastStep(mem, &last);
        RunStats s;
        s.steps = steps;
        s.rejectedSteps = errFails + convFails;
        s.rhsEvaluations = rhs + lsRhs;
        s.jacobianEvaluations = jac;
        s.newtonIterations = newton;
        s.lastStepSize = last;
        return s;
    }

    static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
        auto* me = static_cast<CvodeBdfStepper*>(self);
        me->model_.stateDerivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
        return 0;
    }

    static void recordError(int code, const char* module, const char* function, char* msg, void* self) {
        auto* me = static_cast<CvodeBdfStepper*>(self);
        me->lastError_ = std::string(function) + " (" + module + ", code " + std::to_string(code) + "): " + msg;
    }

    const Model& model_;
    sundials::Context context_;
    sundials::Vector y_;
    std::unique_ptr<void, CvodeDeleter> memory_;
    sundials::Matrix matrix_;
    sundials::LinearSolver solver_;
    std::unique_ptr<StructuredLinearSolver> structured_;
    std::string lastError_;
    sundials::RunningTotals totals_;
};

}  // namespace

std::unique_ptr<Stepper> makeCvodeBdfStepper(const Model& model, const SolverOptions& options,
                                             const double* y0) {
    return std::make_unique<CvodeBdfStepper>(model, options, y0);
}

}  // namespace rfem
