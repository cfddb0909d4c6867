#include "cluster/mpi_launch.hpp"

#include <cstdlib>

namespace hillray::cluster {

std::optional<std::string> mpiLaunchVariable() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    const char* value = std::getenv(name);
    if (value != nullptr && *value != '\0') return std::string(name) + "=" + value;
  }
  return std::nullopt;
}

}  // namespace hillray::cluster
