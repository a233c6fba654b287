// SUNDIALS ARKODE (ARKStep), fully implicit: an L-stable diagonally implicit Runge–Kutta
// method of order solver.max_order (2–5; 5 is ARK5(4)8L[2]SA's ESDIRK), adaptive, with
// Newton iterations solved by the structured linear solver. L-stability damps the stiff,
// undamped high modes that BDF orders 3–5 struggle with.
#include <arkode/arkode_arkstep.h>
#include <nvector/nvector_serial.h>

#include <memory>
#include <string>

#include "stepper.hpp"
#include "sundials_handles.hpp"
#include "structured_linear_solver.hpp"

namespace rfem {
namespace {

constexpr const char* kArkodeMethod = "arkode-dirk";
void checkArkode(int flag, const char* function) { sundials::check(flag, kArkodeMethod, function); }
template <class T>
T* checkArkodeHandle(T* handle, const char* function) { return sundials::checkHandle(handle, kArkodeMethod, function); }

struct ArkodeDeleter { void operator()(void* mem) const { ARKStepFree(&mem); } };

class ArkodeDirkStepper final : public Stepper {
public:
    ArkodeDirkStepper(const Model& model, const SolverOptions& options, const double* y0) : model_(model) {
        const sunindextype N = model.stateSize();
        SUNContext ctx = nullptr;
        checkArkode(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
        context_.reset(ctx);
        y_.reset(checkArkodeHandle(N_VNew_Serial(N, ctx), "N_VNew_Serial"));
        std::copy(y0, y0 + N, N_VGetArrayPointer(y_.get()));
        memory_.reset(checkArkodeHandle(ARKStepCreate(nullptr, &ArkodeDirkStepper::rhs, 0.0, y_.get(), ctx), "ARKStepCreate"));
        void* mem = memory_.get();
        checkArkode(ARKStepSetErrHandlerFn(mem, &ArkodeDirkStepper::recordError, this), "ARKStepSetErrHandlerFn");
        checkArkode(ARKStepSetUserData(mem, this), "ARKStepSetUserData");
        checkArkode(ARKStepSStolerances(mem, options.rtol, options.atol), "ARKStepSStolerances");
        checkArkode(ARKStepSetOrder(mem, std::min(5, std::max(2, options.maxOrder))), "ARKStepSetOrder");
        checkArkode(ARKStepSetMaxNumSteps(mem, std::max(1L, options.maxSteps)), "ARKStepSetMaxNumSteps");
        // the maximum-order predictor: fewer Newton iterations and rejected steps on this problem
        checkArkode(ARKStepSetPredictorMethod(mem, 1), "ARKStepSetPredictorMethod");
        IntegratorProbe probe;
        probe.gamma = [mem](double& g) { return ARKStepGetCurrentGamma(mem, &g); };
        probe.time = [mem](double& t) { return ARKStepGetCurrentTime(mem, &t); };
        probe.state = [mem](N_Vector& y) { return ARKStepGetCurrentState(mem, &y); };
        probe.steps = [mem](long& n) { return ARKStepGetNumSteps(mem, &n); };
        probe.convergenceFailures = [mem](long& n) { return ARKStepGetNumNonlinSolvConvFails(mem, &n); };
        structured_ = std::make_unique<StructuredLinearSolver>(model, probe);
        solver_.reset(checkArkodeHandle(structured_->create(ctx), "SUNLinSolNewEmpty"));
        checkArkode(ARKStepSetLinearSolver(mem, solver_.get(), nullptr), "ARKStepSetLinearSolver");
    }

    void advanceTo(double tout, double* y) override {
        double t = 0.0;
        const int flag = ARKStepEvolve(memory_.get(), tout, y_.get(), &t, ARK_NORMAL);
        if (flag < 0) throw StepperFailure("arkode-dirk: " + lastError_, t);
        const double* yv = N_VGetArrayPointer(y_.get());
        std::copy(yv, yv + model_.stateSize(), y);
    }

    void restartFrom(double t, const double* y) override {
        totals_.beforeRestart(counters());
        std::copy(y, y + model_.stateSize(), N_VGetArrayPointer(y_.get()));
        checkArkode(ARKStepReInit(memory_.get(), nullptr, &ArkodeDirkStepper::rhs, t, y_.get()), "ARKStepReInit");
    }

    RunStats stats() const override {
        return totals_.total(counters(), structured_ ? structured_->jacobianEvaluations() : 0);
    }

private:
    // the counters of SUNDIALS since the last (re-)initialisation
    RunStats counters() const {
        void* mem = memory_.get();
        long steps = 0, fe = 0, fi = 0, newton = 0, errFails = 0, convFails = 0;
        double last = 0.0;
        ARKStepGetNumSteps(mem, &steps);
        ARKStepGetNumRhsEvals(mem, &fe, &fi);
        ARKStepGetNumNonlinSolvIters(mem, &newton);
        ARKStepGetNumErrTestFails(mem, &errFails);
        ARKStepGetNumNonlinSolvConvFails(mem, &convFails);
        ARKStepGetLastStep(mem, &last);
        RunStats s;
        s.steps = steps;
        s.rejectedSteps = errFails + convFails;
        s.rhsEvaluations = fe + fi;
        s.jacobianEvaluations = 0;
        s.newtonIterations = newton;
        s.lastStepSize = last;
        return s;
    }

    static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
        static_cast<ArkodeDirkStepper*>(self)->model_.stateDerivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
        return 0;
    }

    static void recordError(int code, const char* module, const char* function, char* msg, void* self) {
        static_cast<ArkodeDirkStepper*>(self)->lastError_ =
            std::string(function) + " (" + module + ", code " + std::to_string(code) + "): " + msg;
    }

    const Model& model_;
    sundials::Context context_;
    sundials::Vector y_;
    std::unique_ptr<void, ArkodeDeleter> memory_;
    sundials::LinearSolver solver_;
    std::unique_ptr<StructuredLinearSolver> structured_;
    std::string lastError_;
    sundials::RunningTotals totals_;
};

}  // namespace

std::unique_ptr<Stepper> makeArkodeDirkStepper(const Model& model, const SolverOptions& options, const double* y0) {
    return std::make_unique<ArkodeDirkStepper>(model, options, y0);
}

}  // namespace rfem
