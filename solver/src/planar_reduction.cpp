// model.coordinates = "planar": the model on the in-plane coordinates only (Model::planarView).
// Where planarMotion() holds, the out-of-plane coordinates stay zero, so the reduced state is
// embedded into the full one, the full equations are evaluated and their in-plane rows kept:
// exact for every variant, with the variants' own code untouched. Two RFEs share a 12-block
// of the reduced state, so that every method's block-tridiagonal algebra applies unchanged on
// half as many blocks.
#include <Eigen/Core>
#include <atomic>
#include <stdexcept>

#include "rfem/model.hpp"
#include "scratch_buffer.hpp"

namespace rfem {

struct Model::PlanarPacking {
    std::shared_ptr<const Model> full;  // the same link on all coordinates
    std::array<int, 3> kept{};           // in-plane components of q_i (0..5)
    int n = 0;                           // RFEs
    int blocks = 0;                      // ⌈n/2⌉
    std::vector<int> index;              // fullIndex of every reduced state, precomputed
    long id = 0;                         // unique per view, for the per-thread zeroed buffer

    // the full state index of slot s (0..11) of block b, or −1 for the phantom RFE
    int fullIndex(int b, int s) const {
        const int half = s < 6 ? 0 : 6, within = s % 6;
        const int rfe = 2 * b + within / 3;
        if (rfe >= n) return -1;
        return 12 * rfe + half + kept[within % 3];
    }
};

Model Model::planarView(int normalAxis) const {
    if (normalAxis != 0 && normalAxis != 1)
        throw std::invalid_argument("planarView: the plane's normal must be axis 1 or 2 of {r} (0 or 1)");
    if (planar_) throw std::invalid_argument("planarView: already a planar view");
    Model view = *this;
    auto packing = std::make_shared<PlanarPacking>();
    packing->full = std::make_shared<const Model>(*this);
    // normal axis 2: x1, x3, φ2 move; normal axis 1: x2, x3, φ1
    packing->kept = normalAxis == 1 ? std::array<int, 3>{0, 2, 4} : std::array<int, 3>{1, 2, 3};
    packing->n = div_.n;
    packing->blocks = (div_.n + 1) / 2;
    static std::atomic<long> views{0};
    packing->id = ++views;
    for (int b = 0; b < packing->blocks; ++b)
        for (int s = 0; s < 12; ++s) packing->index.push_back(packing->fullIndex(b, s));
    view.planarDofs_ = 6 * packing->blocks;
    view.planar_ = std::move(packing);
    return view;
}

namespace {

// writes the in-plane entries of `full` only: its out-of-plane ones must be zero already
void scatterPlanar(const std::vector<int>& index, const double* reduced, double* full) {
    for (size_t r = 0; r < index.size(); ++r)
        if (index[r] >= 0) full[index[r]] = reduced[r];
}

}  // namespace

void Model::embedPlanar(const double* reduced, double* full) const {
    std::fill(full, full + 12 * planar_->n, 0.0);
    scatterPlanar(planar_->index, reduced, full);
}

void Model::projectPlanar(const double* full, double* reduced) const {
    const std::vector<int>& index = planar_->index;
    for (size_t r = 0; r < index.size(); ++r) reduced[r] = index[r] >= 0 ? full[index[r]] : 0.0;
}

void Model::planarStateDerivative(double t, const double* y, double* ydot) const {
    const size_t size = 12 * static_cast<size_t>(planar_->n);
    std::vector<double>& work = scratchBuffer(ScratchSlot::PlanarStates, 2 * size);
    // the out-of-plane entries of the full state are zeroed once per thread and view (nothing
    // else writes this slot), so that each call writes only the in-plane ones
    thread_local long zeroedFor = 0;
    if (zeroedFor != planar_->id) {
        std::fill(work.begin(), work.begin() + static_cast<std::ptrdiff_t>(size), 0.0);
        zeroedFor = planar_->id;
    }
    scatterPlanar(planar_->index, y, work.data());
    planar_->full->stateDerivative(t, work.data(), work.data() + size);
    projectPlanar(work.data() + size, ydot);
}

void Model::planarStateJacobian(double t, const double* y, BlockJacobian& out) const {
    const PlanarPacking& p = *planar_;
    const size_t size = 12 * static_cast<size_t>(p.n);
    std::vector<double>& work = scratchBuffer(ScratchSlot::PlanarJacobianState, size);
    embedPlanar(y, work.data());
    thread_local BlockJacobian full;  // reused: its blocks are allocated once per thread and n
    p.full->stateJacobian(t, work.data(), full);
    using Block = Eigen::Matrix<double, 12, 12>;
    out.lower.assign(p.blocks, Block::Zero());
    out.diag.assign(p.blocks, Block::Zero());
    out.upper.assign(p.blocks, Block::Zero());
    // ∂ẏ_full[r, i]/∂y_full[c, j], zero beyond the neighbours
    auto fullEntry = [&](int r, int i, int c, int j) -> double {
        if (c == r) return full.diag[r](i, j);
        if (c == r - 1) return full.lower[r](i, j);
        if (c == r + 1) return full.upper[r](i, j);
        return 0.0;
    };
    for (int b = 0; b < p.blocks; ++b)
        for (int s = 0; s < 12; ++s) {
            const int row = p.fullIndex(b, s);
            for (int nb = b - 1; nb <= b + 1; ++nb) {
                if (nb < 0 || nb >= p.blocks) continue;
                Block& target = nb == b ? out.diag[b] : nb < b ? out.lower[b] : out.upper[b];
                for (int s2 = 0; s2 < 12; ++s2) {
                    const int col = p.fullIndex(nb, s2);
                    if (row < 0) {
                        // the phantom RFE: q̇ = q̇ and q̈ = 0, at rest
                        if (nb == b && s < 6 && s2 == s + 6) target(s, s2) = 1.0;
                        continue;
                    }
                    if (col < 0) continue;
                    target(s, s2) = fullEntry(row / 12, row % 12, col / 12, col % 12);
                }
            }
        }
}

}  // namespace rfem
