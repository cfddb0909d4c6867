// MpiWorld over the MPI module (mpi_module.hpp), opened by the first MpiWorld: a process that
// never distributes a render never loads Open MPI.
#include "cluster/mpi_world.hpp"

#include "cluster/mpi_module.hpp"
#include "platform/module_loader.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>
#include <thread>

#ifndef HILLRAY_MPI_MODULE_PATH
#error "HILLRAY_MPI_MODULE_PATH (the module's build location) must be defined"
#endif
#ifndef HILLRAY_MODULE_INSTALL_DIRECTORY
#error "HILLRAY_MODULE_INSTALL_DIRECTORY (the installed modules' directory, relative to the executable's) must be defined"
#endif

namespace hillray::cluster {
namespace {

// Open MPI opens its components with dlopen, and they look for its symbols: RTLD_GLOBAL.
constinit platform::LazyModule<HillrayMpi> mpiModule(
    {"MPI", "hillray uses to share a render between processes", "HILLRAY_MPI_MODULE",
     HILLRAY_MPI_MODULE_PATH, HILLRAY_MODULE_INSTALL_DIRECTORY, HILLRAY_MPI_MODULE_ENTRY, true},
    HILLRAY_MPI_MODULE_ABI);

const HillrayMpi& mpi() { return mpiModule.table(); }

void check(int code) {
  if (code == 0) return;
  throw std::runtime_error(mpi().lastError());
}

// The largest piece of a broadcast: MPI counts are ints.
constexpr std::size_t broadcastPiece = std::size_t{1} << 30;

}  // namespace

bool builtWithMpi() { return true; }

MpiWorld::MpiWorld() { check(mpi().start(&rank_, &size_)); }

MpiWorld::~MpiWorld() {
  if (finalize_) mpi().finish();
}

std::string MpiWorld::host() const {
  char name[256];
  const int length = mpi().host(name, static_cast<int>(sizeof name));
  if (length < 0) return "?";
  return std::string(name, static_cast<size_t>(length));
}

void MpiWorld::send(int destination, int tag, std::string_view bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error("MPI: a message over 2 GiB");
  check(mpi().send(destination, tag, bytes.data(), static_cast<int>(bytes.size())));
}

std::optional<Message> MpiWorld::tryReceive() {
  int arrived = 0;
  Message message;
  int count = 0;
  check(mpi().probe(&arrived, &message.source, &message.tag, &count));
  if (!arrived) return std::nullopt;
  message.bytes.resize(static_cast<size_t>(count));
  check(mpi().receive(message.bytes.data(), count, message.source, message.tag));
  return message;
}

std::optional<Message> MpiWorld::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Short sleeps between polls: a message waits at most about this long, and a waiting rank
  // costs next to nothing.
  constexpr auto pollInterval = std::chrono::microseconds(200);
  for (;;) {
    if (std::optional<Message> message = tryReceive()) return message;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(pollInterval);
  }
}

void MpiWorld::broadcast(std::string& bytes, int root) {
  std::uint64_t size = bytes.size();
  check(mpi().broadcast(&size, 1, 1, root));
  bytes.resize(static_cast<size_t>(size));
  for (std::size_t at = 0; at < bytes.size(); at += broadcastPiece) {
    const std::size_t piece = std::min(broadcastPiece, bytes.size() - at);
    check(mpi().broadcast(bytes.data() + at, static_cast<int>(piece), 0, root));
  }
}

}  // namespace hillray::cluster
