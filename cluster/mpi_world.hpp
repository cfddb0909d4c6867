#pragma once
// The MPI calls hillray makes, in one small class: start and end MPI, this process's rank
// and the number of ranks, point-to-point messages of bytes, a broadcast of bytes.
//
// Only the thread that made the MpiWorld calls it (MPI_THREAD_FUNNELED); a rank's render
// threads never do. Receives poll (MPI_Iprobe) rather than block, so a waiting rank can look
// at Ctrl-C and other messages, and does not spin a core as Open MPI's blocking receive does.
// Messages are the sender's bytes as they are: every rank runs the same hillray binary on
// machines of the same architecture (docs/cluster.md).
//
// hillray does not link Open MPI: the first MpiWorld opens the MPI module (mpi_module.hpp,
// platform/module_loader.hpp), and if that fails, throws std::runtime_error naming each path
// tried ("MPI, which hillray uses to share a render between processes, is not available: ...").

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace hillray::cluster {

// True when this hillray was built with MPI (cluster/CMakeLists.txt).
bool builtWithMpi();

struct Message {
  int source = 0;
  int tag = 0;
  std::string bytes;
};

class MpiWorld {
 public:
  // MPI_Init_thread. Throws std::runtime_error when built without MPI, when the MPI module
  // cannot be loaded, or when MPI cannot start.
  MpiWorld();
  // MPI_Finalize, unless abandon() was called.
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // The name of the machine this rank runs on (MPI_Get_processor_name).
  std::string host() const;

  // Sends `bytes` to rank `destination` under `tag` (0 <= tag < 32768), returning when the
  // buffer may be reused (MPI_Send). Throws std::runtime_error if MPI reports an error.
  void send(int destination, int tag, std::string_view bytes);
  // The next message that has arrived (from any rank, any tag), or none.
  std::optional<Message> tryReceive();
  // The next message, waiting for it up to `timeout` (polling; none when it runs out).
  std::optional<Message> receive(std::chrono::milliseconds timeout);
  // Rank `root`'s `bytes` on every rank (in pieces, so any size goes; waiting by polling).
  void broadcast(std::string& bytes, int root);
  // The job is being ended by its launcher (a rank died, or it was cancelled): skip
  // MPI_Finalize, which waits for every rank and would wait for a dead one until the launcher
  // kills this process too.
  void abandon() { finalize_ = false; }
  bool abandoned() const { return !finalize_; }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool finalize_ = true;
};

}  // namespace hillray::cluster
