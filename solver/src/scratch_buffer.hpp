// Per-thread work vectors for the hot paths (every right-hand side, Jacobian and output sample),
// reused across calls so that none of them allocates. Each user has a slot of its own, so that a
// buffer in use is never handed to a callee: the named slots say who holds which.
#pragma once

#include <cstddef>
#include <vector>

namespace rfem {

enum class ScratchSlot {
    RightHandSide,          // Model::stateDerivative (q, v, forces)
    JacobianBase,           // the exact variant's difference-quotient Jacobian: ẏ at y,
    JacobianPerturbed,      //   ẏ at the perturbed state,
    JacobianState,          //   and that state
    ExactElasticState,      // Model::exactElasticForces: q spread into a state
    SampleCoordinates,      // integrate's output samples: q taken out of y
    PlanarStates,           // a planar view's full state and rate (planar_reduction.cpp)
    PlanarJacobianState,    //   and the full state its Jacobian is taken at
    PlanarForces,           // a planar view's in-plane forces (its small-angle assembly)
    PlanarSdeForces,        //   and its SDEs' forces
    Count
};

/// The slot's vector, at least `size` long (contents as the slot's last user left them).
inline std::vector<double>& scratchBuffer(ScratchSlot slot, std::size_t size) {
    thread_local std::vector<double> buffers[static_cast<int>(ScratchSlot::Count)];
    std::vector<double>& b = buffers[static_cast<int>(slot)];
    if (b.size() < size) b.resize(size);
    return b;
}

}  // namespace rfem
