// Division of the link into RFEs and SDEs (docs/model.md §2): the paper's Tables 2 and 3 (as
// corrected), conservation of mass, centre and second moment for any n, flexibilities that add
// up in series, SDE offsets η, and rejection of bad input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "test_support.hpp"

namespace rfem {
namespace {

// |a − b| ≤ tol·|b| (tol relative to the expected value).
void expectRel(double a, double b, double tol, const std::string& what) {
    EXPECT_LE(std::abs(a - b), tol * std::abs(b)) << what << ": got " << a << ", expected " << b;
}

// ∫_a^b f(x) dx for a function that is constant on each segment: Σ f_s · |[a,b] ∩ segment s|.
template <class PerSegment>
double integrateOverSegments(const std::vector<Segment>& segs, double a, double b, PerSegment f) {
    double sum = 0.0, x0 = 0.0;
    for (const Segment& s : segs) {
        const double lo = std::max(a, x0), hi = std::min(b, x0 + s.length);
        if (hi > lo) sum += f(s, lo, hi);
        x0 += s.length;
    }
    return sum;
}

// Segment containing x (independent of rfem::segmentAt): the first whose end exceeds x.
const Segment& segmentContaining(const std::vector<Segment>& segs, double x) {
    double end = 0.0;
    for (const Segment& s : segs) {
        end += s.length;
        if (x < end) return s;
    }
    return segs.back();
}

// Three segments of different lengths and sections (no special ratio): boundaries fall anywhere.
std::vector<Segment> threeSegments() {
    std::vector<Segment> segs = test::paperSegments();
    Segment s3 = segs[0];
    s3.length = 1.3, s3.F = 2.1e-4, s3.J1 = 6.0e-8, s3.J2 = 9.0e-8, s3.kappa = 1.1e-7, s3.a1 = 1.7,
    s3.a2 = 2.4, s3.e = -0.01, s3.rho = 7800.0, s3.E = 2.1e11, s3.G = 8.1e10;
    segs.push_back(s3);
    return segs;
}

// Table 2 of the paper as corrected in docs/model.md §2, for n = 3k on the paper's link (B2 = 2B1).
void checkTable2(int k) {
    const std::vector<Segment> segs = test::paperSegments();
    const int n = 3 * k;
    const LinkDivision div = divideLink(segs, n);
    ASSERT_EQ(div.n, n);
    ASSERT_EQ(static_cast<int>(div.elements.size()), n + 1);
    const Segment &s1 = segs[0], &s2 = segs[1];
    const double rho = s1.rho, F1 = s1.F, F2 = s2.F;
    const double D = (8.0 / 3.0 + 16.0 / 3.0) / n;  // (42)
    expectRel(div.delta, D, 1e-14, "delta");
    const double m1 = rho * F1 * D / 2, m2 = rho * F2 * D / 2;
    const double rk = (F1 + 3 * F2) / (4 * (F1 + F2)) * D;  // (45b)
    for (int i = 1; i <= n; ++i) {
        const RigidElement& el = div.elements[i];
        const std::string at = "n=" + std::to_string(n) + " RFE " + std::to_string(i);
        double h1, h2, h3, h4, x3c;
        if (i < k) {
            h4 = rho * F1 * D, h1 = h4 * s1.J2 / F1, h2 = h4 * s1.J1 / F1, h3 = h4 * D * D / 12;
            x3c = i * D;  // (45a)
        } else if (i == k) {
            h4 = m1 + m2;
            h1 = m1 * s1.J2 / F1 + m2 * s2.J2 / F2;
            h2 = m1 * s1.J1 / F1 + m2 * s2.J1 / F2;
            h3 = m1 * D * D / 48 + m1 * std::pow(rk - D / 4, 2) + m2 * D * D / 48 +
                 m2 * std::pow(rk - 3 * D / 4, 2);
            x3c = D / 2 + (k - 1) * D + rk;  // (45b)
        } else if (i < n) {
            h4 = rho * F2 * D, h1 = h4 * s2.J2 / F2, h2 = h4 * s2.J1 / F2, h3 = h4 * D * D / 12;
            x3c = i * D;  // (45a)
        } else {
            h4 = rho * F2 * D / 2, h1 = h4 * s2.J2 / F2, h2 = h4 * s2.J1 / F2, h3 = h4 * D * D / 48;
            x3c = (n - 1) * D + 0.75 * D;  // (45c) corrected
        }
        expectRel(el.h1, h1, 1e-12, at + " h1");
        expectRel(el.h2, h2, 1e-12, at + " h2");
        expectRel(el.h3, h3, 1e-12, at + " h3");
        expectRel(el.m, h4, 1e-12, at + " h4");
        expectRel(el.x3c, x3c, 1e-12, at + " x3c");
    }
    // RFE 0 (not in the table): the half element [0, Δ/2] in segment 1
    const RigidElement& e0 = div.elements[0];
    expectRel(e0.m, rho * F1 * D / 2, 1e-12, "RFE 0 m");
    expectRel(e0.x3c, D / 4, 1e-12, "RFE 0 x3c");
    expectRel(e0.h3, rho * F1 * D / 2 * D * D / 48, 1e-12, "RFE 0 h3");
}

// Table 2 for n = 6 (k = 2): the paper's division.
TEST(LinkDivision, PaperTable2ForSixElements) { checkTable2(2); }

// Table 2 for n = 12 (k = 4): same formulas, another k.
TEST(LinkDivision, PaperTable2ForTwelveElements) { checkTable2(4); }

// Primary division: RFE extents [0, Δ/2], [(i−½)Δ, (i+½)Δ], [(n−½)Δ, L] tile the link.
TEST(LinkDivision, ElementExtentsTileTheLink) {
    for (int n = 1; n <= 7; ++n) {
        const LinkDivision div = divideLink(test::paperSegments(), n);
        const double D = 8.0 / n;
        ASSERT_EQ(static_cast<int>(div.elements.size()), n + 1);
        EXPECT_NEAR(div.elements[0].x3begin, 0.0, 1e-15);
        EXPECT_NEAR(div.elements[0].x3end, D / 2, 1e-13);
        for (int i = 1; i <= n; ++i) {
            EXPECT_NEAR(div.elements[i].x3begin, (i - 0.5) * D, 1e-13) << "n=" << n << " i=" << i;
            EXPECT_NEAR(div.elements[i].x3end, i == n ? 8.0 : (i + 0.5) * D, 1e-13) << "n=" << n << " i=" << i;
        }
    }
}

// For any n (also n ≠ 3k, where RFEs span a boundary, and n = 0) the RFEs carry the link's mass, centre,
// second moment ∫x3² dm (parallel axis) and ∫x1² dm, ∫x2² dm exactly.
TEST(LinkDivision, MassMomentsOfWholeLinkAreConserved) {
    for (const auto& segs : {test::paperSegments(), threeSegments()}) {
        double L = 0.0;
        for (const Segment& s : segs) L += s.length;
        const auto mass = [](const Segment& s, double a, double b) { return s.rho * s.F * (b - a); };
        const auto first = [](const Segment& s, double a, double b) { return s.rho * s.F * (b * b - a * a) / 2; };
        const auto second = [](const Segment& s, double a, double b) {
            return s.rho * s.F * (b * b * b - a * a * a) / 3;
        };
        const auto j2 = [](const Segment& s, double a, double b) { return s.rho * s.J2 * (b - a); };
        const auto j1 = [](const Segment& s, double a, double b) { return s.rho * s.J1 * (b - a); };
        const double M = integrateOverSegments(segs, 0, L, mass);
        const double S1 = integrateOverSegments(segs, 0, L, first);
        const double S2 = integrateOverSegments(segs, 0, L, second);
        const double H1 = integrateOverSegments(segs, 0, L, j2);
        const double H2 = integrateOverSegments(segs, 0, L, j1);
        for (int n = 0; n <= 13; ++n) {
            const LinkDivision div = divideLink(segs, n);
            double m = 0, s1 = 0, s2 = 0, h1 = 0, h2 = 0;
            for (const RigidElement& el : div.elements) {
                m += el.m;
                s1 += el.m * el.x3c;
                s2 += el.h3 + el.m * el.x3c * el.x3c;
                h1 += el.h1;
                h2 += el.h2;
            }
            const std::string at = "segments=" + std::to_string(segs.size()) + " n=" + std::to_string(n);
            expectRel(div.length, L, 1e-14, at + " L");
            expectRel(m, M, 1e-12, at + " mass");
            expectRel(s1 / m, S1 / M, 1e-12, at + " centre of mass");
            expectRel(s2, S2, 1e-12, at + " ∫x3² dm");
            expectRel(h1, H1, 1e-12, at + " Σh1 = ρ∫J2");
            expectRel(h2, H2, 1e-12, at + " Σh2 = ρ∫J1");
        }
    }
}

// Each RFE on its own, for n = 4 (RFE 1 spans the boundary at 8/3): m, x3c, h3 of its pieces.
TEST(LinkDivision, ElementSpanningSegmentBoundary) {
    const std::vector<Segment> segs = test::paperSegments();
    const LinkDivision div = divideLink(segs, 4);  // Δ = 2: RFE 1 = [1, 3] ⊃ 8/3
    const RigidElement& el = div.elements[1];
    const double r = segs[0].rho, a = 1.0, b = 8.0 / 3.0, c = 3.0;
    const double ma = r * segs[0].F * (b - a), mb = r * segs[1].F * (c - b);
    const double xa = (a + b) / 2, xb = (b + c) / 2;
    const double m = ma + mb, xc = (ma * xa + mb * xb) / m;
    const double h3 = ma * (b - a) * (b - a) / 12 + ma * (xa - xc) * (xa - xc) + mb * (c - b) * (c - b) / 12 +
                      mb * (xb - xc) * (xb - xc);
    expectRel(el.m, m, 1e-12, "m");
    expectRel(el.x3c, xc, 1e-12, "x3c");
    expectRel(el.h3, h3, 1e-12, "h3");
    expectRel(el.h1, r * (segs[0].J2 * (b - a) + segs[1].J2 * (c - b)), 1e-12, "h1");
    expectRel(el.h2, r * (segs[0].J1 * (b - a) + segs[1].J1 * (c - b)), 1e-12, "h2");
}

// Table 3 as corrected in docs/model.md §2, n = 6: SDEs 1..k in segment 1, k+1..n in segment 2.
TEST(LinkDivision, PaperTable3ForSixElements) {
    const std::vector<Segment> segs = test::paperSegments();
    const int n = 6, k = 2;
    const LinkDivision div = divideLink(segs, n);
    ASSERT_EQ(static_cast<int>(div.springs.size()), n);
    const double D = 8.0 / n;
    for (int i = 1; i <= n; ++i) {
        const Segment& s = segs[i <= k ? 0 : 1];
        const SpringDampingElement& sde = div.springs[i - 1];
        const std::string at = "SDE " + std::to_string(i);
        expectRel(sde.c[0], s.G * s.F / (s.a1 * D), 1e-12, at + " c1");
        expectRel(sde.c[1], s.G * s.F / (s.a2 * D), 1e-12, at + " c2");
        expectRel(sde.c[2], s.E * s.F / D, 1e-12, at + " c3");
        expectRel(sde.k[0], s.E * s.J1 / D, 1e-12, at + " k1");
        expectRel(sde.k[1], s.E * s.J2 / D, 1e-12, at + " k2");
        expectRel(sde.k[2], s.G * s.kappa / D, 1e-12, at + " k3");
        EXPECT_NEAR(sde.x3e, (i - 0.5) * D, 1e-13) << at << " x3e (44)";
    }
}

// The secondary pieces tile [0, L], so the flexibilities add up: Σ 1/k = ∫ dx/(stiffness·length).
TEST(LinkDivision, FlexibilitiesAddUpToTheWholeLink) {
    for (const auto& segs : {test::paperSegments(), threeSegments()}) {
        double L = 0.0;
        for (const Segment& s : segs) L += s.length;
        // flexibility per unit length of each of c1, c2, c3, k1, k2, k3
        const std::array<std::function<double(const Segment&)>, 6> flex = {
            [](const Segment& s) { return s.a1 / (s.G * s.F); }, [](const Segment& s) { return s.a2 / (s.G * s.F); },
            [](const Segment& s) { return 1 / (s.E * s.F); },    [](const Segment& s) { return 1 / (s.E * s.J1); },
            [](const Segment& s) { return 1 / (s.E * s.J2); },   [](const Segment& s) { return 1 / (s.G * s.kappa); }};
        for (int n = 1; n <= 13; ++n) {
            const LinkDivision div = divideLink(segs, n);
            ASSERT_EQ(static_cast<int>(div.springs.size()), n);
            for (int j = 0; j < 6; ++j) {
                const double whole = integrateOverSegments(
                    segs, 0, L, [&](const Segment& s, double a, double b) { return flex[j](s) * (b - a); });
                double sum = 0.0;
                for (const SpringDampingElement& sde : div.springs) sum += 1.0 / (j < 3 ? sde.c[j] : sde.k[j - 3]);
                expectRel(sum, whole, 1e-12,
                          "segments=" + std::to_string(segs.size()) + " n=" + std::to_string(n) + " j=" +
                              std::to_string(j));
            }
        }
    }
}

// n = 4 on the paper's link: SDE 2 stands for [2, 4] ⊃ 8/3, the series combination of its parts.
TEST(LinkDivision, SpringSpanningBoundaryIsSeriesCombination) {
    const std::vector<Segment> segs = test::paperSegments();
    const LinkDivision div = divideLink(segs, 4);
    const Segment &s1 = segs[0], &s2 = segs[1];
    const double l1 = 8.0 / 3.0 - 2.0, l2 = 4.0 - 8.0 / 3.0;
    const SpringDampingElement& sde = div.springs[1];
    auto series = [](double k1, double k2) { return k1 * k2 / (k1 + k2); };
    expectRel(sde.k[0], series(s1.E * s1.J1 / l1, s2.E * s2.J1 / l2), 1e-12, "k1");
    expectRel(sde.k[1], series(s1.E * s1.J2 / l1, s2.E * s2.J2 / l2), 1e-12, "k2");
    expectRel(sde.k[2], series(s1.G * s1.kappa / l1, s2.G * s2.kappa / l2), 1e-12, "k3");
    expectRel(sde.c[0], series(s1.G * s1.F / (s1.a1 * l1), s2.G * s2.F / (s2.a1 * l2)), 1e-12, "c1");
    expectRel(sde.c[1], series(s1.G * s1.F / (s1.a2 * l1), s2.G * s2.F / (s2.a2 * l2)), 1e-12, "c2");
    expectRel(sde.c[2], series(s1.E * s1.F / l1, s2.E * s2.F / l2), 1e-12, "c3");
    // its neighbours lie inside one segment each
    expectRel(div.springs[0].k[0], s1.E * s1.J1 / 2.0, 1e-12, "SDE 1 k1");
    expectRel(div.springs[2].k[0], s2.E * s2.J1 / 2.0, 1e-12, "SDE 3 k1");
}

// η_l, η_p = (0, e, x3e − x3c) with e of the segment containing x3e, for several n.
TEST(LinkDivision, SpringOffsetsFromElementCentres) {
    for (const auto& segs : {test::paperSegments(), threeSegments()}) {
        for (int n = 1; n <= 13; ++n) {
            const LinkDivision div = divideLink(segs, n);
            for (int i = 1; i <= n; ++i) {
                const SpringDampingElement& sde = div.springs[i - 1];
                const double x3e = (i - 0.5) * div.length / n;
                const double e = segmentContaining(segs, x3e).e;
                const std::string at = "n=" + std::to_string(n) + " SDE " + std::to_string(i);
                EXPECT_NEAR(sde.x3e, x3e, 1e-13) << at;
                EXPECT_EQ(sde.etaL[0], 0.0) << at;
                EXPECT_EQ(sde.etaP[0], 0.0) << at;
                EXPECT_EQ(sde.etaL[1], e) << at;
                EXPECT_EQ(sde.etaP[1], e) << at;
                EXPECT_NEAR(sde.etaL[2], x3e - div.elements[i - 1].x3c, 1e-13) << at;
                EXPECT_NEAR(sde.etaP[2], x3e - div.elements[i].x3c, 1e-13) << at;
                EXPECT_GT(sde.etaL[2], 0.0) << at << ": SDE lies beyond the centre of l";
                EXPECT_LT(sde.etaP[2], 0.0) << at << ": SDE lies before the centre of p";
            }
        }
    }
}

// For the paper's n = 6: SDEs 1, 2 in segment 1 (e = 0), SDEs 3..6 in segment 2 (e = 0.01875).
TEST(LinkDivision, PaperSpringOffsetsForSixElements) {
    const LinkDivision div = divideLink(test::paperSegments(), 6);
    for (int i = 1; i <= 6; ++i) EXPECT_EQ(div.springs[i - 1].etaP[1], i <= 2 ? 0.0 : 0.01875) << "SDE " << i;
}

// n = 0: a rigid link, one element holding the whole link and no springs.
TEST(LinkDivision, ZeroElementsGivesOneRigidElement) {
    const std::vector<Segment> segs = test::paperSegments();
    const LinkDivision div = divideLink(segs, 0);
    EXPECT_EQ(div.n, 0);
    ASSERT_EQ(div.elements.size(), 1u);
    EXPECT_TRUE(div.springs.empty());
    const double m1 = segs[0].rho * segs[0].F * segs[0].length, m2 = segs[1].rho * segs[1].F * segs[1].length;
    const double x1 = segs[0].length / 2, x2 = segs[0].length + segs[1].length / 2;
    expectRel(div.elements[0].m, m1 + m2, 1e-12, "m");
    expectRel(div.elements[0].x3c, (m1 * x1 + m2 * x2) / (m1 + m2), 1e-12, "x3c");
    EXPECT_NEAR(div.elements[0].x3begin, 0.0, 1e-15);
    EXPECT_NEAR(div.elements[0].x3end, 8.0, 1e-13);
}

// Invalid input is rejected: n < 0, no segments, non-positive or non-finite properties.
TEST(LinkDivision, RejectsBadInput) {
    EXPECT_THROW(divideLink(test::paperSegments(), -1), std::invalid_argument);
    EXPECT_THROW(divideLink({}, 6), std::invalid_argument);
    auto broken = [](auto mutate) {
        std::vector<Segment> segs = test::paperSegments();
        mutate(segs[1]);
        return segs;
    };
    EXPECT_THROW(divideLink(broken([](Segment& s) { s.length = 0.0; }), 6), std::invalid_argument);
    EXPECT_THROW(divideLink(broken([](Segment& s) { s.length = -1.0; }), 6), std::invalid_argument);
    EXPECT_THROW(divideLink(broken([](Segment& s) { s.F = 0.0; }), 6), std::invalid_argument);
    EXPECT_THROW(divideLink(broken([](Segment& s) { s.rho = -2.0; }), 6), std::invalid_argument);
    EXPECT_THROW(divideLink(broken([](Segment& s) { s.E = std::nan(""); }), 6), std::invalid_argument);
    EXPECT_THROW(divideLink(broken([](Segment& s) { s.J2 = 0.0; }), 6), std::invalid_argument);
    EXPECT_THROW(divideLink(broken([](Segment& s) { s.kappa = INFINITY; }), 6), std::invalid_argument);
    EXPECT_NO_THROW(divideLink(test::paperSegments(), 0));
}

// Shear form factors are ≥ 1 by definition (link.hpp); 0 or negative would give an infinite or
// negative shear stiffness, so a non-positive a1 or a2 is a non-physical segment too.
TEST(LinkDivision, RejectsNonPositiveShearFactors) {
    std::vector<Segment> segs = test::paperSegments();
    segs[0].a1 = 0.0;
    EXPECT_THROW(divideLink(segs, 6), std::invalid_argument);
    segs = test::paperSegments();
    segs[1].a2 = -1.5;
    EXPECT_THROW(divideLink(segs, 6), std::invalid_argument);
}

}  // namespace
}  // namespace rfem
