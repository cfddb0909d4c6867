#pragma once
// The interface of the MPI module (mpi_module.cpp, built as the MODULE library hillray_mpi).
// Linking Open MPI binds libmpi, open-rte, open-pal, hwloc, libevent and udev at start-up
// (about 1 ms of CPU per process, docs/performance.md), so nothing in hillray links it:
// mpi_world.cpp opens the module when a render or an accuracy sweep is distributed (started by
// an MPI launcher, seen from the environment by mpi_launch.hpp, or --distributed).
//
// Plain C, so that nothing but these few types crosses the dlopen boundary: no exceptions, no
// C++ objects. Every function catches everything inside the module. A function returning int
// returns 0 on success; otherwise lastError says why, as "MPI: MPI_Send failed: ...".

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// Bump when the table below changes; the loader refuses a module of another version.
#define HILLRAY_MPI_MODULE_ABI 1

// The exported function returning the table.
#define HILLRAY_MPI_MODULE_ENTRY "hillray_mpi"

struct HillrayMpi {
  unsigned abi;  // HILLRAY_MPI_MODULE_ABI

  // MPI_Init_thread with MPI_THREAD_FUNNELED, errors returned rather than aborting the job;
  // this process's rank and the number of ranks.
  int (*start)(int* rank, int* size);
  // MPI_Finalize.
  void (*finish)(void);
  // The name of this rank's machine into `name` (at most `capacity` bytes, not terminated);
  // its length, or -1 if MPI cannot say.
  int (*host)(char* name, int capacity);

  // MPI_Send of `count` bytes to rank `destination` under `tag`.
  int (*send)(int destination, int tag, const void* bytes, int count);
  // Whether a message has arrived (MPI_Iprobe, any source, any tag): *arrived 1 with its
  // source, tag and size in bytes, or 0.
  int (*probe)(int* arrived, int* source, int* tag, int* count);
  // MPI_Recv of the message `probe` found.
  int (*receive)(void* bytes, int count, int source, int tag);
  // MPI_Ibcast of `count` elements (of 8-byte unsigned integers if `words`, else bytes) from
  // rank `root`, waited for by polling with short sleeps (a waiting rank does not spin a core
  // as Open MPI's blocking collectives do).
  int (*broadcast)(void* buffer, int count, int words, int root);

  // Why the last call on this thread failed; valid until the next call on this thread.
  const char* (*lastError)(void);
};

typedef const struct HillrayMpi* (*HillrayMpiEntry)(void);

#ifdef __cplusplus
}
#endif
