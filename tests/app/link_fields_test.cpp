// The fields the 3D view colours the link by, on a static tip-loaded cantilever solved here
// from the model's own stiffness (K by columns of elasticForces): the bending moment at the
// SDEs is P·(L − x3e), linear along the link, by moment equilibrium of the RFEs beyond each
// cut; no twist, no axial force; the SDE strain energies add up to ½ fᵀq.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "render/assets.hpp"
#include "render/link_fields.hpp"

namespace rfem::render {
namespace {

Model cantilever(int n) {
    ModelDefinition d;
    Segment thick, thin;
    thick.length = 1.0;
    thin.length = 2.0, thin.F = 7.3e-5, thin.J1 = 8.2e-9, thin.J2 = 4.9e-9, thin.kappa = 2.4e-11, thin.a1 = 3.2, thin.a2 = 1.5;
    d.segments = {thick, thin};
    d.n = n;
    d.variant = Variant::Linear;
    return Model(d);
}

// q of K q = f for a force P along axis 1 at the tip (x3 = L on RFE n).
std::vector<double> tipLoadedStatics(const Model& model, double P) {
    const int dofs = model.dofs();
    Eigen::MatrixXd K(dofs, dofs);
    std::vector<double> unit(static_cast<size_t>(dofs), 0.0), column(static_cast<size_t>(dofs));
    for (int j = 0; j < dofs; ++j) {
        unit[static_cast<size_t>(j)] = 1.0;
        model.elasticForces(unit.data(), column.data());
        K.col(j) = Eigen::Map<const Eigen::VectorXd>(column.data(), dofs);
        unit[static_cast<size_t>(j)] = 0.0;
    }
    const RigidElement& last = model.division().elements.back();
    Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs);
    f(dofs - 6) = P;                                        // the force on RFE n's mass centre
    f(dofs - 2) = (model.division().length - last.x3c) * P;  // and its moment about it, (0, 0, a) × (P, 0, 0)
    const Eigen::VectorXd q = K.fullPivLu().solve(f);
    return {q.data(), q.data() + dofs};
}

TEST(LinkFields, BendingMomentOfATipLoadedCantileverIsPTimesTheLever) {
    for (int n : {3, 12, 30}) {
        const Model model = cantilever(n);
        const double P = 40.0, L = model.division().length;
        const std::vector<double> q = tipLoadedStatics(model, P);
        const std::vector<double> bending = sdeFieldValues(model, q.data(), LinkField::BendingMoment);
        const std::vector<double> twist = sdeFieldValues(model, q.data(), LinkField::Twist);
        const std::vector<double> axial = sdeFieldValues(model, q.data(), LinkField::AxialForce);
        ASSERT_EQ(bending.size(), static_cast<size_t>(n));
        for (int i = 1; i <= n; ++i) {
            const double x3e = model.division().springs[static_cast<size_t>(i - 1)].x3e;
            EXPECT_NEAR(bending[static_cast<size_t>(i - 1)], P * (L - x3e), 1e-7 * P * L) << "n = " << n << ", SDE " << i;
            EXPECT_NEAR(twist[static_cast<size_t>(i - 1)], 0.0, 1e-9 * P * L);
            EXPECT_NEAR(axial[static_cast<size_t>(i - 1)], 0.0, 1e-9 * P);
        }
        // the strain energy of the SDEs is the work of the load: ½ P u1(tip) + ½ (moment) φ2
        const std::vector<double> energy = sdeFieldValues(model, q.data(), LinkField::StrainEnergy);
        double total = 0.0;
        for (double e : energy) total += e;
        const RigidElement& last = model.division().elements.back();
        const double work = 0.5 * P * q[q.size() - 6] + 0.5 * (L - last.x3c) * P * q[q.size() - 2];
        EXPECT_NEAR(total, work, 1e-9 * work) << "n = " << n;
    }
}

TEST(LinkFields, NamesUnitsAndColours) {
    LinkField f = LinkField::None;
    EXPECT_EQ(parseLinkField("bending", f), "");
    EXPECT_EQ(f, LinkField::BendingMoment);
    EXPECT_STREQ(linkFieldUnit(f), "N m");
    EXPECT_EQ(parseLinkField("axial", f), "");
    EXPECT_STREQ(linkFieldUnit(f), "N");
    EXPECT_NE(parseLinkField("stress", f), "");
    float lo[3], hi[3], mid[3];
    fieldColor(0.0, 0.0, 1.0, lo);
    fieldColor(1.0, 0.0, 1.0, hi);
    fieldColor(0.5, 0.0, 1.0, mid);
    EXPECT_GT(lo[2], lo[0] + 0.3f);  // low is blue
    EXPECT_GT(hi[0], hi[2] + 0.3f);  // high is red
    EXPECT_GT(mid[1], 0.7f);         // in between, light
    for (const float* c : {lo, mid, hi}) EXPECT_GT(c[0] + c[1] + c[2], 1.2f) << "readable on the dark background";
    // continuous: a small step in value is a small step in colour
    for (double v = 0.0; v < 1.0; v += 0.01) {
        float a[3], b[3];
        fieldColor(v, 0.0, 1.0, a);
        fieldColor(v + 0.01, 0.0, 1.0, b);
        for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(a[k] - b[k]), 0.05f);
    }
    const std::vector<double> rest = sdeFieldValues(cantilever(3), nullptr, LinkField::BendingMoment);
    for (double v : rest) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace rfem::render

namespace rfem::render {
namespace {

const std::string kAssets = std::string(RFEM_SCENES_DIR) + "/../assets";

TEST(Assets, TheColourMapFileIsTheOneInUseAndMistakesAreNamed) {
    const ColorMap file = loadColorMap(kAssets + "/colormap.csv");
    ASSERT_EQ(file.stops.size(), activeColorMap().stops.size()) << "the built-in copy follows assets/colormap.csv";
    for (size_t k = 0; k < file.stops.size(); ++k)
        for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(file.stops[k][c], activeColorMap().stops[k][c]) << "stop " << k;
    float mid[3];
    file.colorAt(0.5, mid);
    EXPECT_FLOAT_EQ(mid[0], file.stops[2][1]);

    const std::string bad = ::testing::TempDir() + "rfem_bad_colormap.csv";
    std::ofstream(bad) << "# a comment\nposition,red,green,blue\n0,0,0,0\n0.5,0.2,x,0.1\n1,1,1,1\n";
    try {
        loadColorMap(bad);
        ADD_FAILURE() << "a malformed colour map was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad + ":4: 'x'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(loadColorMap(kAssets + "/no-such-file.csv"), std::runtime_error);
}

TEST(Assets, AMissingFolderIsSaidWithWhereItWasLookedFor) {
    ::setenv("RFEM_ASSETS", "/nonexistent/assets", 1);
    try {
        assetsDirectory();
        ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/assets"), std::string::npos) << e.what();
    }
    ::unsetenv("RFEM_ASSETS");
}

}  // namespace
}  // namespace rfem::render
