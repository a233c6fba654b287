#include "view/model_checks.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "view/profile_editing.hpp"

namespace rfem::view {

double estimateOmegaFirst(const Model& model) {
    const int nd = model.dofs();
    if (nd == 0) return 0.0;
    // K couples an RFE with its two neighbours only, so unit vectors whose RFEs lie three
    // apart never share a row: 18 probes of K·e recover the whole banded matrix. A tiny scale
    // makes the quadratic part Ω of nonlinear variants negligible.
    const double scale = 1e-12;
    const int stride = 18;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd probe(nd), force(nd);
    for (int colour = 0; colour < stride; ++colour) {
        probe.setZero();
        for (int j = colour; j < nd; j += stride) probe[j] = scale;
        model.elasticForces(probe.data(), force.data());
        for (int j = colour; j < nd; j += stride) {
            const int block = j / 6;
            const int rowBegin = std::max(0, 6 * (block - 1)), rowEnd = std::min(nd, 6 * (block + 2));
            for (int r = rowBegin; r < rowEnd; ++r)
                if (force[r] != 0.0) entries.emplace_back(r, j, force[r] / scale);
        }
    }
    Eigen::SparseMatrix<double> K(nd, nd);
    K.setFromTriplets(entries.begin(), entries.end());
    // the linearised strain (34) leaves K slightly unsymmetric; LDLT reads one triangle only
    K = 0.5 * (Eigen::SparseMatrix<double>(K.transpose()) + K);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(K);
    if (factor.info() != Eigen::Success) return 0.0;

    Eigen::VectorXd mass(nd);
    const LinkDivision& div = model.division();
    for (int i = 0; i < model.rfeCount(); ++i) mass.segment<6>(6 * i) = massDiagonal(div.elements[i + 1]);
    // subspace inverse iteration on K x = λ M x: the two bending directions have nearly
    // equal frequencies, which a single vector separates only slowly
    const int width = std::min(nd, 4);
    Eigen::MatrixXd X(nd, width);
    for (int c = 0; c < width; ++c)
        for (int k = 0; k < nd; ++k) X(k, c) = 1.0 + 0.37 * std::sin(1.3 * k + 2.1 * c) + (k % (c + 2) == 0);
    Eigen::MatrixXd KX(nd, width);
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
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(Kr, Mr);
        if (ritz.info() != Eigen::Success) return 0.0;
        X = X * ritz.eigenvectors();  // M-orthonormal Ritz vectors, lowest first
        const double next = ritz.eigenvalues()[0];
        const bool converged = it > 3 && std::abs(next - lambda) < 1e-12 * std::abs(next);
        lambda = next;
        if (converged) break;
    }
    return std::sqrt(std::max(lambda, 0.0));
}

ModelFigures computeModelFigures(const Model& model, const Scene& scene) {
    ModelFigures f;
    f.dofs = model.dofs();
    if (f.dofs > 0) {
        f.omegaMax = estimateOmegaMax(model);
        f.rk4Limit = f.omegaMax > 0.0 ? rk4StabilityLimit(f.omegaMax) : 0.0;
        f.omegaFirst = estimateOmegaFirst(model);
    }
    for (const DhJoint& joint : scene.model.base.joints)
        if (joint.type == DhJoint::Type::Rotary)
            f.peakJointRate = std::max(f.peakJointRate, peakRate(joint.profile, scene.time.end));
    return f;
}

double peakRotation(const std::vector<SharedSample>& samples) {
    double peak = 0.0;
    for (const SharedSample& s : samples)
        for (std::size_t rfe = 0; rfe < s->q.size() / 6; ++rfe)
            for (std::size_t j = 3; j < 6; ++j) peak = std::max(peak, std::abs(s->q[6 * rfe + j]));  // φ1..φ3
    return peak;
}

std::vector<std::string> modelWarnings(const Scene& scene, const ModelFigures& f, double peakRotationRad) {
    std::vector<std::string> warnings;
    std::ostringstream w;
    if (scene.model.variant == Variant::Linear && f.omegaFirst > 0.0 && f.peakJointRate > f.omegaFirst) {
        w << "linear variant: the joints spin at up to " << f.peakJointRate
          << " rad/s, above the first natural frequency " << f.omegaFirst
          << " rad/s; without the stiffening Omega(q) the link is unstable there (use nonlinear)";
        warnings.push_back(w.str());
        w.str("");
    }
    if (peakRotationRad > kSmallAngleLimit && scene.model.variant != Variant::Exact) {
        const double phi2 = peakRotationRad * peakRotationRad;
        w << std::setprecision(3) << "element rotations reach " << peakRotationRad << " rad (" << peakRotationRad * 180.0 / M_PI
          << " deg) > " << kSmallAngleLimit << " rad, the small-angle range of the model: sin(phi) ~ phi is off by "
          << 100.0 * phi2 / 6.0 << " %, cos(phi) ~ 1 by " << 100.0 * phi2 / 2.0
          << " % there, and the link cannot shorten as it bends";
        if (scene.model.variant == Variant::Linear || scene.model.variant == Variant::StaticLinear)
            w << "; the linear variant is unreliable here";
        w << " (model.variant = exact keeps finite rotations)";
        warnings.push_back(w.str());
        w.str("");
        w << std::setprecision(6);
    }
    if (scene.model.variant == Variant::Exact && scene.solver.method == "modal") {
        warnings.push_back("modal projects on the modes of the small-deflection model and cannot integrate the exact "
                           "variant: choose one of " + methodNamesOtherThan("modal"));
    }
    if (scene.solver.method == "rk4" && f.rk4Limit > 0.0 && scene.solver.dt > f.rk4Limit) {
        w << "rk4: dt = " << scene.solver.dt << " s is above the stability limit " << f.rk4Limit
          << " s (2*sqrt(2)/omega_max); the run will diverge";
        warnings.push_back(w.str());
    }
    return warnings;
}

}  // namespace rfem::view
