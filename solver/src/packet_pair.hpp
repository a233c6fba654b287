// Two doubles as one SSE packet, for the loops that work on two RFEs or two coordinates at a
// time (the same operations in the same order as one by one, so the same results to the bit).
//
// A packet made of two scalars, Pair(a, b), is built by GCC through the stack where registers
// run short: two 8-byte stores read back by one 16-byte load, which the processor cannot forward
// (a stall of ~15 cycles each). Measured with perf on a planar run at n = 60: such loads held a
// quarter of the right-hand side's samples and a third of the energies'. So packets are loaded
// from memory only: contiguous (loadPair) or from two addresses into the two halves (gatherPair).
#pragma once

#include <Eigen/Core>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rfem {

using Pair = Eigen::Array2d;

inline Pair loadPair(const double* p) { return Eigen::Map<const Pair>(p); }
inline void storePair(double* p, const Pair& x) {
    Eigen::Map<Pair> to(p);
    to = x;
}

// (*low, *high) with loads straight into the packet's halves
inline Pair gatherPair(const double* low, const double* high) {
#if defined(__SSE2__)
    Pair p;
    _mm_store_pd(p.data(), _mm_loadh_pd(_mm_load_sd(low), high));
    return p;
#else
    return Pair(*low, *high);
#endif
}

// the packet's halves to two addresses
inline void scatterPair(double* low, double* high, const Pair& x) {
#if defined(__SSE2__)
    const __m128d v = _mm_load_pd(x.data());
    _mm_store_sd(low, v);
    _mm_storeh_pd(high, v);
#else
    *low = x[0], *high = x[1];
#endif
}

// x with its lane `lane` (0 or 1) replaced by v, by register moves: a lane written to memory and
// read back at once with its packet would stall the load
inline Pair setLane(const Pair& x, int lane, double v) {
#if defined(__SSE2__)
    const __m128d p = _mm_load_pd(x.data()), value = _mm_set_sd(v);
    Pair out;
    _mm_store_pd(out.data(), lane == 0 ? _mm_move_sd(p, value) : _mm_unpacklo_pd(p, value));
    return out;
#else
    Pair out = x;
    out[lane] = v;
    return out;
#endif
}

// (low, x's lane 0), by register moves
inline Pair joinLow(double low, const Pair& x) {
#if defined(__SSE2__)
    Pair out;
    _mm_store_pd(out.data(), _mm_unpacklo_pd(_mm_set_sd(low), _mm_load_pd(x.data())));
    return out;
#else
    return Pair(low, x[0]);
#endif
}

// (x0, y0) and (x1, y1) from packets x, y, by register moves: lanes stored one by one and read
// back as packets would stall those loads
inline void transposePairs(const Pair& x, const Pair& y, Pair& lows, Pair& highs) {
#if defined(__SSE2__)
    const __m128d a = _mm_load_pd(x.data()), b = _mm_load_pd(y.data());
    _mm_store_pd(lows.data(), _mm_unpacklo_pd(a, b));
    _mm_store_pd(highs.data(), _mm_unpackhi_pd(a, b));
#else
    lows = Pair(x[0], y[0]), highs = Pair(x[1], y[1]);
#endif
}

}  // namespace rfem
