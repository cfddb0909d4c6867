// MpiWorld in a build without MPI (HILLRAY_MPI=OFF, or no MPI found): it never starts.
#include "cluster/mpi_world.hpp"

#include <stdexcept>

namespace hillray::cluster {

bool builtWithMpi() { return false; }

MpiWorld::MpiWorld() {
  throw std::runtime_error(
      "this hillray was built without MPI, so it cannot share a render between processes "
      "(install libopenmpi-dev and configure again: docs/cluster.md)");
}
MpiWorld::~MpiWorld() = default;
std::string MpiWorld::host() const { return {}; }
void MpiWorld::send(int, int, std::string_view) {}
std::optional<Message> MpiWorld::tryReceive() { return std::nullopt; }
std::optional<Message> MpiWorld::receive(std::chrono::milliseconds) { return std::nullopt; }
void MpiWorld::broadcast(std::string&, int) {}

}  // namespace hillray::cluster
