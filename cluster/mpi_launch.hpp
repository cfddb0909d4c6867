#pragma once
// Whether this process was started by an MPI launcher, seen from the environment before MPI
// is initialised (so a plain `hillray render` never touches MPI): Open MPI's mpirun sets
// OMPI_COMM_WORLD_SIZE, PMIx launchers (Open MPI, Slurm's srun --mpi=pmix) PMIX_RANK, and
// PMI-1/PMI-2 launchers (MPICH's, srun --mpi=pmi2) PMI_SIZE.

#include <optional>
#include <string>

namespace hillray::cluster {

// "NAME=value" of the first variable above that is set (not empty), or none.
std::optional<std::string> mpiLaunchVariable();

}  // namespace hillray::cluster
