#include "platform/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <mutex>

namespace hillray::platform {
namespace {

// Lock-free, so the signal handler may store to it (a lock-free atomic is async-signal-safe).
std::atomic<int> lastSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

std::mutex scopesMutex;
int scopes = 0;
struct sigaction previousInterrupt {};
struct sigaction previousTerminate {};

extern "C" void onStopSignal(int number) { lastSignal.store(number); }

}  // namespace

InterruptScope::InterruptScope() {
  const std::lock_guard lock(scopesMutex);
  if (scopes++ > 0) return;
  lastSignal.store(0);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // reads and writes carry on; poll() still returns EINTR
  sigaction(SIGINT, &action, &previousInterrupt);
  sigaction(SIGTERM, &action, &previousTerminate);
}

InterruptScope::~InterruptScope() {
  const std::lock_guard lock(scopesMutex);
  if (--scopes > 0) return;
  sigaction(SIGINT, &previousInterrupt, nullptr);
  sigaction(SIGTERM, &previousTerminate, nullptr);
}

bool InterruptScope::requested() const { return lastSignal.load() != 0; }

int InterruptScope::signal() const { return lastSignal.load(); }

}  // namespace hillray::platform
