// The MPI module (mpi_module.hpp): every MPI call hillray makes, behind a plain C table.
// Built as the MODULE library hillray_mpi, which alone links Open MPI.
#include "cluster/mpi_module.hpp"

#include <mpi.h>

#include <chrono>
#include <exception>
#include <string>
#include <thread>

namespace {

thread_local std::string lastErrorText;

int fail(std::string message) {
  lastErrorText = std::move(message);
  return 1;
}

int fail(int code, const char* what) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return fail(std::string("MPI: ") + what + " failed: " + std::string(text, static_cast<size_t>(length)));
}

int checked(int code, const char* what) { return code == MPI_SUCCESS ? 0 : fail(code, what); }

// Runs `body` (returning 0 or the result of fail), turning any exception into a failure.
template <typename Body>
int guarded(Body body) noexcept {
  try {
    return body();
  } catch (const std::exception& error) {
    return fail(std::string("MPI: ") + error.what());
  } catch (...) {
    return fail("MPI: unknown error");
  }
}

int start(int* rank, int* size) {
  return guarded([&] {
    int provided = 0;
    if (checked(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread") != 0) return 1;
    // Errors come back as codes (then exceptions), not as MPI's default abort of the job.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      return fail("MPI: this MPI library cannot be used from a program with threads (MPI_THREAD_FUNNELED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    return 0;
  });
}

void finish() { MPI_Finalize(); }

int host(char* name, int capacity) {
  char text[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  if (MPI_Get_processor_name(text, &length) != MPI_SUCCESS) return -1;
  const int copied = length < capacity ? length : capacity;
  for (int i = 0; i < copied; ++i) name[i] = text[i];
  return copied;
}

int send(int destination, int tag, const void* bytes, int count) {
  return guarded([&] {
    return checked(MPI_Send(bytes, count, MPI_BYTE, destination, tag, MPI_COMM_WORLD), "MPI_Send");
  });
}

int probe(int* arrived, int* source, int* tag, int* count) {
  return guarded([&] {
    MPI_Status status;
    if (checked(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, arrived, &status), "MPI_Iprobe") != 0)
      return 1;
    if (!*arrived) return 0;
    *source = status.MPI_SOURCE;
    *tag = status.MPI_TAG;
    return checked(MPI_Get_count(&status, MPI_BYTE, count), "MPI_Get_count");
  });
}

int receive(void* bytes, int count, int source, int tag) {
  return guarded([&] {
    return checked(MPI_Recv(bytes, count, MPI_BYTE, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  });
}

int broadcast(void* buffer, int count, int words, int root) {
  return guarded([&] {
    MPI_Request request;
    if (checked(MPI_Ibcast(buffer, count, words ? MPI_UINT64_T : MPI_BYTE, root, MPI_COMM_WORLD, &request),
                "MPI_Ibcast") != 0) {
      return 1;
    }
    // Polling with short sleeps, as MpiWorld::receive does.
    for (;;) {
      int done = 0;
      if (checked(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Ibcast") != 0) return 1;
      if (done) return 0;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
}

const char* lastError() { return lastErrorText.c_str(); }

constexpr HillrayMpi table{HILLRAY_MPI_MODULE_ABI, start, finish, host, send, probe, receive, broadcast, lastError};

}  // namespace

extern "C" __attribute__((visibility("default"))) const HillrayMpi* hillray_mpi() { return &table; }
