// rfem verify's study (studies/verify.hpp): its theory against closed forms, the RFEM statics
// against the division's exact formula, and the observed orders on the uniform beam.
#include <gtest/gtest.h>

#include <cmath>

#include "rfem/studies/verify.hpp"
#include "test_support.hpp"

namespace rfem::studies {
namespace {

const VerifyQuantity& quantity(const VerifyResult& r, const std::string& key) {
    for (const VerifyQuantity& q : r.quantities)
        if (q.key == key) return q;
    throw std::invalid_argument("no quantity " + key);
}

TEST(Verify, UniformBeamAgainstClosedFormsAndOrders) {
    const Scene scene = loadScene(test::scenePath("uniform_spinup.toml"));
    const VerifyResult r = runVerify(scene);
    ASSERT_EQ(r.ns, verifyDivisions());
    const Segment& s = scene.model.segments[0];
    const double L = s.length;

    // statics: the theory is the Timoshenko cantilever's closed form; the RFEM at n is the
    // division's P L³/(3EJ)(1 − 1/(4n²)) + a P L/(GF) (MODEL.md §7), to 1e-9
    const VerifyQuantity& f1 = quantity(r, "tip_force_1");
    const double beam = std::pow(L, 3) / (3 * s.E * s.J2) + s.a1 * L / (s.G * s.F);
    EXPECT_NEAR(f1.theory, beam, 1e-12 * beam);
    for (size_t k = 0; k < r.ns.size(); ++k) {
        const int n = r.ns[k];
        const double division = std::pow(L, 3) / (3 * s.E * s.J2) * (1 - 1.0 / (4.0 * n * n)) + s.a1 * L / (s.G * s.F);
        EXPECT_NEAR(f1.division[k], division, 1e-12 * division);
        EXPECT_NEAR(f1.value[k], division, 1e-9 * division) << n;
        EXPECT_LT(f1.divisionError[k], 1e-9);
    }
    EXPECT_NEAR(f1.order.back(), 2.0, 0.02);
    // a tip moment: exact at every n, M L²/(2EJ)
    const VerifyQuantity& m2 = quantity(r, "tip_moment_2");
    EXPECT_NEAR(m2.theory, L * L / (2 * s.E * s.J2), 1e-12 * m2.theory);
    for (double e : m2.error) EXPECT_LT(e, 1e-9);

    // torsion: the Saint-Venant shaft, ω = (π/2L) √(Gκ / (ρ(J1 + J2)))
    const VerifyQuantity& tw = quantity(r, "torsion");
    EXPECT_NEAR(tw.theory, M_PI / (2 * L) * std::sqrt(s.G * s.kappa / (s.rho * (s.J1 + s.J2))), 1e-9 * tw.theory);
    // bending: Timoshenko lies just below Euler–Bernoulli's (1.875104)² √(EJ/(ρFL⁴)) for this
    // slender beam (radius of gyration / L ≈ 1.3e-3)
    const VerifyQuantity& b1 = quantity(r, "bending_1");
    const double euler = std::pow(1.8751040687, 2) * std::sqrt(s.E * s.J2 / (s.rho * s.F * std::pow(L, 4)));
    EXPECT_LT(b1.theory, euler);
    EXPECT_GT(b1.theory, euler * (1 - 1e-4));
    // the frequencies converge at order 2 (bending from above: its springs are stiff where the
    // shape curves; torsion from below: its inertias are lumped)
    for (const char* key : {"bending_1", "bending_2", "torsion"}) {
        const VerifyQuantity& q = quantity(r, key);
        ASSERT_TRUE(q.available) << key;
        for (size_t k = 2; k < r.ns.size(); ++k) EXPECT_NEAR(q.order[k], 2.0, 0.05) << key << " n = " << r.ns[k];
        EXPECT_LT(q.error.back(), 1e-3) << key;
        if (std::string(key) != "torsion") EXPECT_GT(q.value.back(), q.theory) << key;
        else EXPECT_LT(q.value.back(), q.theory);
    }
    // the table and the CSV carry every n and quantity
    const std::string csv = verifyCsv(r);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 7 * 6);
    EXPECT_NE(verifyTable(r).find("first torsion frequency"), std::string::npos);
}

// The paper's link: two segments, segment 2's shear centre offset. Statics have theory (with the
// twist e·P); the frequencies couple (bending with twist and stretching) and are not available.
TEST(Verify, PaperLinkSaysWhatTheoryApplies) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"));
    const VerifyResult r = runVerify(scene, {3, 6, 12, 24});
    for (const char* key : {"bending_1", "bending_2", "torsion"}) EXPECT_FALSE(quantity(r, key).available) << key;
    const VerifyQuantity& f1 = quantity(r, "tip_force_1");
    for (double e : f1.divisionError) EXPECT_LT(e, 1e-9);
    EXPECT_NEAR(f1.order.back(), 2.0, 0.1);
    // n = 3k keeps each spring inside one segment: the moment is exact there
    for (double e : quantity(r, "tip_moment_2").error) EXPECT_LT(e, 1e-9);
}

// The stepped link without the offset: the transfer-matrix theory across the two segments is
// what the RFEM frequencies converge to, at order 2.
TEST(Verify, SteppedLinkFrequenciesConvergeAtOrderTwo) {
    const Scene scene = loadScene(test::scenePath("spinup.toml"), {"beam.segments[1].e=0.0"});
    const VerifyResult r = runVerify(scene, {6, 12, 24, 48});
    for (const char* key : {"bending_1", "bending_2", "torsion"}) {
        const VerifyQuantity& q = quantity(r, key);
        ASSERT_TRUE(q.available) << key;
        EXPECT_NEAR(q.order.back(), 2.0, 0.03) << key;
    }
}

}  // namespace
}  // namespace rfem::studies
