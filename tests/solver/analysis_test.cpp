// The analysis at rest (analysis.hpp) against independent computations: K by probing the elastic
// forces, the frequencies by a dense generalised eigen-decomposition, the modes' orthogonality.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "rfem/analysis.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

Model paperLink(int n, Variant v) {
    ModelDefinition d;
    d.segments = test::paperSegments();
    d.n = n;
    d.variant = v;
    return Model(d);
}

TEST(Analysis, StiffnessIsTheTangentOfTheElasticForcesAtRest) {
    for (Variant v : {Variant::Nonlinear, Variant::StaticLinear, Variant::Exact}) {
        const Model model = paperLink(5, v);
        const Eigen::MatrixXd K(stiffnessMatrix(model));
        // the exact variant's forces by central differences (its Ω does not scale out at 1e-30)
        Eigen::MatrixXd probed = test::probedStiffness(model);
        if (v == Variant::Exact) {
            const auto forces = [&](const Eigen::VectorXd& q) {
                Eigen::VectorXd f(q.size());
                model.elasticForces(q.data(), f.data());
                return f;
            };
            probed = test::finiteDifferenceJacobian(forces, Eigen::VectorXd::Zero(model.dofs()), 1e-7);
        }
        EXPECT_LT(test::relativeError(K, probed), v == Variant::Exact ? 1e-7 : 1e-12) << variantName(v);
    }
}

TEST(Analysis, FrequenciesMatchADenseEigenSolve) {
    const Model model = paperLink(8, Variant::Nonlinear);
    const Eigen::MatrixXd K = test::probedStiffness(model);
    const Eigen::VectorXd M = test::massVector(model);
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()),
                                                                        Eigen::MatrixXd(M.asDiagonal()));
    const double lowest = std::sqrt(eig.eigenvalues()[0]), highest = std::sqrt(eig.eigenvalues().maxCoeff());
    EXPECT_NEAR(lowestFrequency(model), lowest, 1e-9 * lowest);
    EXPECT_NEAR(highestFrequency(model), highest, 1e-5 * highest);
    const NaturalModes modes = naturalModes(model, 5);
    ASSERT_EQ(modes.omega.size(), 5);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(modes.omega[k], std::sqrt(eig.eigenvalues()[k]), 1e-8 * modes.omega[k]);
    const Eigen::MatrixXd PtMP = modes.shapes.transpose() * M.asDiagonal() * modes.shapes;
    EXPECT_LT((PtMP - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-10) << "mass-normalised";
    const Eigen::MatrixXd PtKP = modes.shapes.transpose() * (0.5 * (K + K.transpose())) * modes.shapes;
    EXPECT_LT((PtKP - Eigen::MatrixXd(modes.omega.array().square().matrix().asDiagonal())).norm(),
              1e-8 * modes.omega.array().square().maxCoeff());
    EXPECT_THROW(naturalModes(paperLink(kMaxDenseModesRfes + 1, Variant::Nonlinear), 3), std::invalid_argument);
    EXPECT_EQ(highestFrequency(paperLink(0, Variant::Rigid)), 0.0);
    EXPECT_EQ(lowestFrequency(paperLink(0, Variant::Rigid)), 0.0);
}

TEST(Analysis, StepProposals) {
    SolverOptions o;
    TimeGrid t{30.0, 0.01};
    const LinkFrequencies f{4.0, 7000.0};
    o.method = Method::Gauss6;
    o.dt = 1e-4;
    EXPECT_DOUBLE_EQ(proposeStep(o, Method::Newmark, t, f), 2.0 * M_PI / 4.0 / kCollocationStepsPerPeriod);
    EXPECT_DOUBLE_EQ(proposeStep(o, Method::Radau5, t, f), 1e-4) << "kept between the two collocation methods";
    o.method = Method::Rk4;
    o.dt = 0.05;
    EXPECT_DOUBLE_EQ(proposeStep(o, Method::Gauss6, t, f), kExplicitStepFraction * rk4StabilityLimit(7000.0));
    o.method = Method::Newmark;
    EXPECT_DOUBLE_EQ(proposeStep(o, Method::Gauss6, t, f), kNewmarkStep);
    o.method = Method::CvodeBdf;
    EXPECT_DOUBLE_EQ(proposeStep(o, Method::Gauss6, t, f), 0.05) << "the adaptive methods do not use dt";
    EXPECT_DOUBLE_EQ(rk4StabilityLimit(1.0), 2.0 * std::sqrt(2.0));
}

}  // namespace
}  // namespace rfem
