#include "platform/terminal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>

namespace hillray::platform {
namespace {

int positiveEnvironmentNumber(const char* name) {
  const char* text = std::getenv(name);
  if (text == nullptr) return 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return (end != text && *end == '\0' && value > 0 && value < 100000) ? static_cast<int>(value) : 0;
}

// Closes a descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

bool isTerminal(int fd) { return isatty(fd) != 0; }

bool dumbTerminal() {
  const char* term = std::getenv("TERM");
  return term == nullptr || *term == '\0' || std::string(term) == "dumb";
}

std::optional<TerminalSize> terminalSize(int fd) {
  winsize size{};
  if (ioctl(fd, TIOCGWINSZ, &size) != 0 || size.ws_col == 0 || size.ws_row == 0) return std::nullopt;
  return TerminalSize{size.ws_col, size.ws_row, size.ws_xpixel, size.ws_ypixel};
}

TerminalSize terminalSizeOrDefault(int fd) {
  if (const std::optional<TerminalSize> size = terminalSize(fd)) return *size;
  TerminalSize size;
  size.columns = positiveEnvironmentNumber("COLUMNS");
  size.rows = positiveEnvironmentNumber("LINES");
  if (size.columns == 0) size.columns = 80;
  if (size.rows == 0) size.rows = 24;
  return size;
}

bool writeAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t written = write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        pollfd wait{fd, POLLOUT, 0};
        poll(&wait, 1, 100);
        continue;
      }
      return false;
    }
    bytes.remove_prefix(static_cast<size_t>(written));
  }
  return true;
}

std::string queryTerminal(std::string_view query, char terminator, std::chrono::milliseconds timeout) {
  if (!isTerminal(STDIN_FILENO) || !isTerminal(STDERR_FILENO)) return {};
  const Descriptor terminal{open("/dev/tty", O_RDWR | O_NOCTTY | O_CLOEXEC)};
  if (terminal.fd < 0 || tcgetpgrp(terminal.fd) != getpgrp()) return {};
  termios saved{};
  if (tcgetattr(terminal.fd, &saved) != 0) return {};
  termios raw = saved;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  if (tcsetattr(terminal.fd, TCSANOW, &raw) != 0) return {};

  std::string reply;
  if (writeAll(terminal.fd, query)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (reply.size() < 256) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) break;
      pollfd wait{terminal.fd, POLLIN, 0};
      const int ready = poll(&wait, 1, static_cast<int>(left.count()));
      if (ready < 0 && errno == EINTR) continue;
      if (ready <= 0) break;
      char c = 0;
      const ssize_t got = read(terminal.fd, &c, 1);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) break;
      reply += c;
      if (c == terminator) break;
    }
  }
  tcsetattr(terminal.fd, TCSANOW, &saved);
  if (reply.empty() || reply.back() != terminator) return {};
  return reply;
}

}  // namespace hillray::platform
