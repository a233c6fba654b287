// Linear analysis of the link at rest (analysis.hpp).
#include "rfem/analysis.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dense_spectrum.hpp"

namespace rfem {

Eigen::SparseMatrix<double> stiffnessMatrix(const Model& model) {
    const int nd = model.dofs();
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<size_t>(nd) * 24);
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    const LinkDivision& div = model.division();
    for (int i = 0; i < div.n; ++i) {  // SDE i + 1 joins RFE i (clamped for i = 0) and RFE i + 1
        const SpringDampingElement& sde = div.springs[static_cast<size_t>(i)];
        const Eigen::Matrix<double, 12, 12> T = sdeTangent(sde, sde.c, sde.k, i == 0 ? nullptr : zero, zero, false);
        const int first = i == 0 ? 1 : 0;  // RFE 0 has no coordinates
        for (int a = first; a < 2; ++a)
            for (int b = first; b < 2; ++b)
                for (int r = 0; r < 6; ++r)
                    for (int c = 0; c < 6; ++c) {
                        const double v = T(6 * a + r, 6 * b + c);
                        if (v != 0.0) entries.emplace_back(6 * (i - 1 + a) + r, 6 * (i - 1 + b) + c, v);
                    }
    }
    Eigen::SparseMatrix<double> K(nd, nd);
    K.setFromTriplets(entries.begin(), entries.end());
    return K;
}

Eigen::VectorXd massDiagonal(const Model& model) {
    Eigen::VectorXd mass(model.dofs());
    for (int i = 0; i < model.rfeCount(); ++i) mass.segment<6>(6 * i) = massDiagonal(model.division().elements[i + 1]);
    return mass;
}

double highestFrequency(const Model& model) {
    const int nd = model.dofs();
    if (nd == 0) return 0.0;
    const Eigen::SparseMatrix<double> K = stiffnessMatrix(model);
    const Eigen::VectorXd invSqrtM = massDiagonal(model).cwiseSqrt().cwiseInverse();
    // power iteration on M^{-1/2} K M^{-1/2}
    Eigen::VectorXd x(nd), Kx(nd);
    for (int k = 0; k < nd; ++k) x[k] = 1.0 + 0.37 * std::sin(1.3 * k);  // no symmetry
    x.normalize();
    double lambda = 0.0;
    for (int it = 0; it < 500; ++it) {
        Kx = invSqrtM.cwiseProduct(K * invSqrtM.cwiseProduct(x));
        const double next = x.dot(Kx);
        x = Kx.normalized();
        if (it > 20 && std::abs(next - lambda) < 1e-10 * std::abs(next)) {
            lambda = next;
            break;
        }
        lambda = next;
    }
    return std::sqrt(std::max(lambda, 0.0));
}

double lowestFrequency(const Model& model) {
    const int nd = model.dofs();
    if (nd == 0) return 0.0;
    const Eigen::SparseMatrix<double> Kraw = stiffnessMatrix(model);
    // LDLT reads one triangle only: factor the symmetric part
    const Eigen::SparseMatrix<double> K = 0.5 * (Eigen::SparseMatrix<double>(Kraw.transpose()) + Kraw);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(K);
    if (factor.info() != Eigen::Success) return 0.0;
    const Eigen::VectorXd mass = massDiagonal(model);
    // subspace inverse iteration on K x = λ M x: the two bending directions have nearly
    // equal frequencies, which a single vector separates only slowly
    const int width = std::min(nd, 4);
    Eigen::MatrixXd X(nd, width), KX(nd, width);
    for (int c = 0; c < width; ++c)
        for (int k = 0; k < nd; ++k) X(k, c) = 1.0 + 0.37 * std::sin(1.3 * k + 2.1 * c) + (k % (c + 2) == 0);
    double lambda = 0.0;
    for (int it = 0; it < 300; ++it) {
        for (int c = 0; c < width; ++c) {
            const Eigen::VectorXd load = mass.cwiseProduct(X.col(c));  // solve() must not alias X
            X.col(c) = factor.solve(load);
        }
        for (int c = 0; c < width; ++c) KX.col(c) = K * X.col(c);
        // Rayleigh–Ritz in span(X)
        const Eigen::MatrixXd Kr = 0.5 * (X.transpose() * KX + KX.transpose() * X);
        const Eigen::MatrixXd Mr = X.transpose() * mass.asDiagonal() * X;
        Eigen::VectorXd ritzValues;
        Eigen::MatrixXd ritzVectors;
        if (!generalizedSymmetricEigen(Kr, Mr, ritzValues, ritzVectors)) return 0.0;
        X = X * ritzVectors;  // M-orthonormal Ritz vectors, lowest first
        const double next = ritzValues[0];
        const bool converged = it > 3 && std::abs(next - lambda) < 1e-12 * std::abs(next);
        lambda = next;
        if (converged) break;
    }
    return std::sqrt(std::max(lambda, 0.0));
}

NaturalModes naturalModes(const Model& model, int count) {
    const int nd = model.dofs();
    if (model.rfeCount() > kMaxDenseModesRfes)
        throw std::invalid_argument("natural modes: n = " + std::to_string(model.rfeCount()) +
                                    " is too large for the dense eigen-decomposition (n ≤ " +
                                    std::to_string(kMaxDenseModesRfes) + ")");
    count = std::clamp(count, 0, nd);
    const Eigen::MatrixXd K(stiffnessMatrix(model));
    const Eigen::VectorXd invSqrtM = massDiagonal(model).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd A = invSqrtM.asDiagonal() * (0.5 * (K + K.transpose())) * invSqrtM.asDiagonal();
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors;
    if (!symmetricEigen(A, values, vectors))
        throw std::runtime_error("natural modes: the symmetric eigen-decomposition did not converge");
    NaturalModes modes;
    modes.omega = values.head(count).cwiseMax(0.0).cwiseSqrt();
    modes.shapes = invSqrtM.asDiagonal() * vectors.leftCols(count);  // ΦᵀMΦ = I
    return modes;
}

double rk4StabilityLimit(double omegaMax) { return methodInfo(Method::Rk4).stabilityRadius / omegaMax; }

double explicitStabilityLimit(const SolverOptions& o, double omegaMax) {
    return methodInfo(o.method).stabilityRadius / omegaMax;
}

LinkFrequencies linkFrequencies(const Model& model) { return {lowestFrequency(model), highestFrequency(model)}; }

double proposeStep(const SolverOptions& solver, Method previous, const TimeGrid& time, const LinkFrequencies& f) {
    const double dt = solver.dt, interval = time.outputInterval;
    if (stepsSpanOutputs(solver.method)) {
        if (stepsSpanOutputs(previous)) return dt;
        const double period = f.lowest > 0.0 ? 2.0 * M_PI / f.lowest : 0.0;
        const double step = period > 0.0 ? period / kCollocationStepsPerPeriod : kCollocationFallbackStep;
        return std::min(step, time.end);
    }
    if (fixedStepExplicit(solver)) {
        const double limit = f.highest > 0.0 ? explicitStabilityLimit(solver, f.highest) : interval;
        if (dt <= interval && dt < limit) return dt;
        return std::min(kExplicitStepFraction * limit, interval);
    }
    if (stepsWithinOutputInterval(solver)) return dt <= interval ? dt : std::min(kNewmarkStep, interval);
    return dt;  // the adaptive methods do not use dt
}

}  // namespace rfem
