#pragma once
// `hillray accuracy` under mpirun or srun (docs/cluster.md): the renders of the measurement
// (every dial's sweep and references) shared between the ranks, each render and all its timing
// runs made by one rank with all its threads, so its time is that rank's alone and the times
// stay comparable (given one rank per machine, on machines of one kind).
//
//   1. Rank 0 loads the scene and sends it, with every file it read, to the others
//      (cli/rank_scene.hpp), as a distributed render does.
//   2. Every rank runs the measurement with a recorder in place of the renders
//      (measurement.hpp's TrialRenders): the list of renders it will ask for, the same on every
//      rank (it depends only on the scene and the options). The ranks check they agree.
//   3. Rank 0 deals the renders by their number to whichever rank asks (its own threads ask
//      too); a rank sends back the first run's image (float64), the median times and the
//      samples per pixel, or what went wrong.
//   4. Rank 0 runs the measurement again with the results in place of the renders: the rows,
//      notes, error maps and best settings are made by the same code, in the same order, as
//      in one process, so every file and the summary are the single process's but for the
//      times. POV-Ray's rows, when asked for, run on rank 0 then (povray need only be
//      installed there).
//
// A rank that cannot load the scene ends the job with an error naming it (exit status 1); a
// rank that dies makes the launcher end the job, and no output is written (accuracy writes
// its files at the end).

#include "cli/accuracy/accuracy_command.hpp"
#include "cli/accuracy/measurement.hpp"

#include <optional>

namespace hillray::cli::accuracy {

// Whether the command is to be shared between MPI ranks: --distributed, or a launcher seen
// in the environment (cluster/mpi_launch.hpp).
bool accuracyIsDistributed(const AccuracyOptions& options);

// Rank 0: the measurements, made by every rank (the output directory is created first); the
// other ranks: none, once their part is done. A job of one rank measures here. Throws what
// measure() throws, std::runtime_error when built without MPI or a rank fails.
std::optional<Measurements> measureOnRanks(const AccuracyOptions& options);

}  // namespace hillray::cli::accuracy
