// `rfem sweep` across the processes of an MPI job (mpirun, srun): rank 0 hands out the points
// one at a time as ranks ask (dynamic load balancing: points differ in cost), runs points
// itself between messages, and gathers and writes every row; the other ranks only run points.
// Built when CMake finds MPI (sweep_mpi.cpp), else sweep_mpi_absent.cpp says so. Nothing else
// links MPI: `rfem run` never loads it.
#pragma once

#include <cstdlib>
#include <memory>

#include "rfem/studies/sweep_local.hpp"

namespace rfem::app::sweep {

/// Whether this process was started by an MPI launcher (Open MPI's mpirun, a PMIx or PMI
/// launcher such as srun --mpi=pmix), from its environment.
inline bool launchedByMpi() {
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

/// Whether this executable was built with MPI.
bool mpiBuiltIn();

/// MPI_Init on construction, MPI_Finalize on destruction. Throws std::runtime_error without MPI.
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }
    /// Every rank waits here for the others; returns rank 0's `status` on every rank.
    int agree(int status) const;

private:
    int rank_ = 0, size_ = 1;
};

/// Runs the points rank 0's `store` lacks over all ranks (`store` is used on rank 0 only; it
/// must have been resumed there). options.jobs is ignored (one point at a time per rank) and so
/// is stopAfter. Returns the points this rank ran.
size_t runSweepMpi(const MpiSession& session, const studies::SweepStudy& study, studies::SweepStore& store,
                   const studies::SweepRunOptions& options);

}  // namespace rfem::app::sweep
