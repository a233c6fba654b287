// rfem built without MPI: the sweep runs on threads only (sweep_mpi.hpp).
#include <stdexcept>

#include "sweep/sweep_mpi.hpp"

namespace rfem::app::sweep {

bool mpiBuiltIn() { return false; }

MpiSession::MpiSession() {
    throw std::runtime_error("this rfem was built without MPI (install libopenmpi-dev and rebuild)");
}
MpiSession::~MpiSession() = default;
int MpiSession::agree(int status) const { return status; }

size_t runSweepMpi(const MpiSession&, const studies::SweepStudy&, studies::SweepStore&, const studies::SweepRunOptions&) {
    throw std::runtime_error("this rfem was built without MPI");
}

}  // namespace rfem::app::sweep
