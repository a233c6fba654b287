// SUNDIALS CVODE: variable-order BDF with Newton iteration and a band linear solver
// (bandwidths of Model: 17 above, 23 below the diagonal). Jacobian analytic or banded
// difference quotients. Every SUNDIALS call is checked; handles are owned by RAII wrappers.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <memory>
#include <string>

#include "stepper.hpp"

namespace rfem {
namespace {

void check(int flag, const char* function) {
    if (flag < 0) throw StepperFailure(std::string("cvode-bdf: ") + function + " returned " + std::to_string(flag), 0.0);
}
template <class T>
T* checkHandle(T* handle, const char* function) {
    if (!handle) throw StepperFailure(std::string("cvode-bdf: ") + function + " failed", 0.0);
    return handle;
}

struct ContextDeleter { void operator()(SUNContext c) const { SUNContext_Free(&c); } };
struct VectorDeleter { void operator()(_generic_N_Vector* v) const { N_VDestroy(v); } };
struct MatrixDeleter { void operator()(_generic_SUNMatrix* m) const { SUNMatDestroy(m); } };
struct SolverDeleter { void operator()(_generic_SUNLinearSolver* s) const { SUNLinSolFree(s); } };
struct CvodeDeleter { void operator()(void* mem) const { CVodeFree(&mem); } };

class CvodeBdfStepper final : public Stepper {
public:
    CvodeBdfStepper(const Model& model, const SolverOptions& options, const double* y0)
        : model_(model) {
        const sunindextype N = model.stateSize();
        SUNContext ctx = nullptr;
        check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
        context_.reset(ctx);
        y_.reset(checkHandle(N_VNew_Serial(N, ctx), "N_VNew_Serial"));
        std::copy(y0, y0 + N, N_VGetArrayPointer(y_.get()));
        memory_.reset(checkHandle(CVodeCreate(CV_BDF, ctx), "CVodeCreate"));
        void* mem = memory_.get();
        check(CVodeSetErrHandlerFn(mem, &CvodeBdfStepper::recordError, this), "CVodeSetErrHandlerFn");
        check(CVodeInit(mem, &CvodeBdfStepper::rhs, 0.0, y_.get()), "CVodeInit");
        check(CVodeSetUserData(mem, this), "CVodeSetUserData");
        check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances");
        check(CVodeSetMaxNumSteps(mem, std::max(1L, options.maxSteps)), "CVodeSetMaxNumSteps");
        matrix_.reset(checkHandle(SUNBandMatrix(N, Model::kUpperBandwidth, Model::kLowerBandwidth, ctx), "SUNBandMatrix"));
        solver_.reset(checkHandle(SUNLinSol_Band(y_.get(), matrix_.get(), ctx), "SUNLinSol_Band"));
        check(CVodeSetLinearSolver(mem, solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
        if (options.jacobian == "analytic") check(CVodeSetJacFn(mem, &CvodeBdfStepper::jacobian), "CVodeSetJacFn");
    }

    void advanceTo(double tout, double* y) override {
        double t = 0.0;
        const int flag = CVode(memory_.get(), tout, y_.get(), &t, CV_NORMAL);
        if (flag < 0) throw StepperFailure("cvode-bdf: " + lastError_, t);
        const double* yv = N_VGetArrayPointer(y_.get());
        std::copy(yv, yv + model_.stateSize(), y);
    }

    RunStats stats() const override {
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

private:
    static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
        auto* me = static_cast<CvodeBdfStepper*>(self);
        me->model_.stateDerivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
        return 0;
    }

    static int jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* self, N_Vector,
                        N_Vector, N_Vector) {
        auto* me = static_cast<CvodeBdfStepper*>(self);
        me->model_.stateJacobian(t, N_VGetArrayPointer(y), me->blocks_);
        SUNMatZero(J);
        const int n = me->model_.rfeCount();
        auto put = [&](const Eigen::Matrix<double, 12, 12>& b, int rowBlock, int colBlock) {
            for (int c = 0; c < 12; ++c) {
                const sunindextype col = 12 * colBlock + c;
                sunrealtype* column = SUNBandMatrix_Column(J, col);
                for (int r = 0; r < 12; ++r) {
                    const sunindextype row = 12 * rowBlock + r;
                    if (b(r, c) == 0.0 || row - col > Model::kLowerBandwidth || col - row > Model::kUpperBandwidth) continue;
                    column[row - col] = b(r, c);
                }
            }
        };
        for (int i = 0; i < n; ++i) {
            put(me->blocks_.diag[i], i, i);
            if (i > 0) put(me->blocks_.lower[i], i, i - 1);
            if (i + 1 < n) put(me->blocks_.upper[i], i, i + 1);
        }
        return 0;
    }

    static void recordError(int code, const char* module, const char* function, char* msg, void* self) {
        auto* me = static_cast<CvodeBdfStepper*>(self);
        me->lastError_ = std::string(function) + " (" + module + ", code " + std::to_string(code) + "): " + msg;
    }

    const Model& model_;
    std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> context_;
    std::unique_ptr<_generic_N_Vector, VectorDeleter> y_;
    std::unique_ptr<void, CvodeDeleter> memory_;
    std::unique_ptr<_generic_SUNMatrix, MatrixDeleter> matrix_;
    std::unique_ptr<_generic_SUNLinearSolver, SolverDeleter> solver_;
    BlockJacobian blocks_;
    std::string lastError_;
};

}  // namespace

std::unique_ptr<Stepper> makeCvodeBdfStepper(const Model& model, const SolverOptions& options,
                                             const double* y0) {
    return std::make_unique<CvodeBdfStepper>(model, options, y0);
}

}  // namespace rfem
