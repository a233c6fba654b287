// Primary division (RFEs with half-length end elements) and secondary division (SDE springs),
// integrated exactly over segments (docs/model.md §2).
#include "rfem/link.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rfem {
namespace {

struct SegmentSpan {
    double begin;
    double end;
};

std::vector<SegmentSpan> segmentSpans(const std::vector<Segment>& segments) {
    std::vector<SegmentSpan> spans;
    double x = 0.0;
    for (const Segment& s : segments) {
        spans.push_back({x, x + s.length});
        x += s.length;
    }
    return spans;
}

// Integrates the mass parameters over [a, b], piece by piece where it spans segments.
RigidElement integrateElement(const std::vector<Segment>& segments,
                              const std::vector<SegmentSpan>& spans, double a, double b) {
    RigidElement el;
    el.x3begin = a;
    el.x3end = b;
    double firstMoment = 0.0;
    for (size_t s = 0; s < segments.size(); ++s) {
        const double lo = std::max(a, spans[s].begin), hi = std::min(b, spans[s].end);
        if (hi <= lo) continue;
        const Segment& seg = segments[s];
        const double len = hi - lo;
        el.m += seg.rho * seg.F * len;
        firstMoment += seg.rho * seg.F * 0.5 * (hi * hi - lo * lo);
        el.h1 += seg.rho * seg.J2 * len;  // ∫x1² dm = ρ ∫ J2 dx3
        el.h2 += seg.rho * seg.J1 * len;  // ∫x2² dm = ρ ∫ J1 dx3
    }
    el.x3c = el.m > 0.0 ? firstMoment / el.m : 0.5 * (a + b);
    for (size_t s = 0; s < segments.size(); ++s) {
        const double lo = std::max(a, spans[s].begin), hi = std::min(b, spans[s].end);
        if (hi <= lo) continue;
        const Segment& seg = segments[s];
        const double u = hi - el.x3c, v = lo - el.x3c;
        el.h3 += seg.rho * seg.F * (u * u * u - v * v * v) / 3.0;
    }
    return el;
}

// Series combination of the parts of the beam piece [a, b]: 1/c = Σ 1/c_part.
void integrateSpring(const std::vector<Segment>& segments, const std::vector<SegmentSpan>& spans,
                     double a, double b, SpringDampingElement& sde) {
    std::array<double, 3> cFlex{}, kFlex{}, dcFlex{}, dkFlex{};
    bool undampedPart = false;
    for (size_t s = 0; s < segments.size(); ++s) {
        const double lo = std::max(a, spans[s].begin), hi = std::min(b, spans[s].end);
        if (hi <= lo) continue;
        const Segment& g = segments[s];
        const double len = hi - lo;
        const std::array<double, 3> c = {g.G * g.F / (g.a1 * len), g.G * g.F / (g.a2 * len),
                                         g.E * g.F / len};
        const std::array<double, 3> k = {g.E * g.J1 / len, g.E * g.J2 / len, g.G * g.kappa / len};
        for (int j = 0; j < 3; ++j) {
            cFlex[j] += 1.0 / c[j];
            kFlex[j] += 1.0 / k[j];
            if (g.retardation > 0.0) {
                dcFlex[j] += 1.0 / (g.retardation * c[j]);
                dkFlex[j] += 1.0 / (g.retardation * k[j]);
            }
        }
        if (g.retardation <= 0.0) undampedPart = true;  // a zero damper in series: no damping
    }
    for (int j = 0; j < 3; ++j) {
        sde.c[j] = 1.0 / cFlex[j];
        sde.k[j] = 1.0 / kFlex[j];
        sde.dc[j] = undampedPart ? 0.0 : 1.0 / dcFlex[j];
        sde.dk[j] = undampedPart ? 0.0 : 1.0 / dkFlex[j];
    }
}

void checkSegments(const std::vector<Segment>& segments) {
    if (segments.empty()) throw std::invalid_argument("the link has no segments");
    for (size_t s = 0; s < segments.size(); ++s) {
        const Segment& g = segments[s];
        const double positive[] = {g.length, g.E, g.G, g.rho, g.F, g.J1, g.J2, g.kappa, g.a1, g.a2};
        for (double v : positive)
            if (!(v > 0.0) || !std::isfinite(v))
                throw std::invalid_argument("segment " + std::to_string(s + 1) +
                                            " has a non-positive or non-finite property");
    }
}

}  // namespace

int segmentAt(const std::vector<Segment>& segments, double x3) {
    double x = 0.0;
    for (size_t s = 0; s < segments.size(); ++s) {
        x += segments[s].length;
        if (x3 < x) return static_cast<int>(s);
    }
    return static_cast<int>(segments.size()) - 1;
}

LinkDivision divideLink(const std::vector<Segment>& segments, int n) {
    if (n < 0) throw std::invalid_argument("n must be ≥ 0");
    checkSegments(segments);
    const std::vector<SegmentSpan> spans = segmentSpans(segments);

    LinkDivision div;
    div.n = n;
    div.length = spans.back().end;
    if (n == 0) {
        div.elements.push_back(integrateElement(segments, spans, 0.0, div.length));
        return div;
    }
    const double d = div.length / n;
    div.delta = d;

    // primary division: RFE 0 = [0, Δ/2], RFE i = [(i−½)Δ, (i+½)Δ], RFE n ends at L
    for (int i = 0; i <= n; ++i) {
        const double a = i == 0 ? 0.0 : (i - 0.5) * d;
        const double b = i == n ? div.length : (i + 0.5) * d;
        div.elements.push_back(integrateElement(segments, spans, a, b));
    }
    // SDE i at (i−½)Δ stands for the beam piece [(i−1)Δ, iΔ] (secondary division)
    for (int i = 1; i <= n; ++i) {
        SpringDampingElement sde;
        sde.x3e = (i - 0.5) * d;
        const double e = segments[segmentAt(segments, sde.x3e)].e;
        sde.etaL = {0.0, e, sde.x3e - div.elements[i - 1].x3c};
        sde.etaP = {0.0, e, sde.x3e - div.elements[i].x3c};
        integrateSpring(segments, spans, (i - 1) * d, i == n ? div.length : i * d, sde);
        div.springs.push_back(sde);
    }
    return div;
}

}  // namespace rfem
