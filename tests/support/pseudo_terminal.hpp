#pragma once
// Runs a program on a pseudo-terminal of a given size, as a user's terminal would run it, and
// collects everything it writes there; the test may act (send a signal, edit a file) as the
// output grows.

#include <gtest/gtest.h>

#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace hillray::testing_support {

struct TerminalRun {
  int status = -1;  // exit status, or 128 + signal when killed by one
  std::string output;
  bool timedOut = false;
  termios finalModes{};  // the terminal's modes after the program ended
};

struct TerminalRunOptions {
  std::filesystem::path directory = ".";
  std::vector<std::string> environment;  // NAME=VALUE, added to (or replacing in) the test's
  unsigned short columns = 80;
  unsigned short rows = 24;
  unsigned short pixelWidth = 0;
  unsigned short pixelHeight = 0;
  std::chrono::milliseconds timeout{30000};
  // Called as output arrives (and ten times a second), with the child's pid, everything so
  // far, and the terminal's master side (to type into, or to answer a query on).
  std::function<void(pid_t child, const std::string& output, int master)> onOutput;
};

inline TerminalRun runOnTerminal(const std::vector<std::string>& arguments, const TerminalRunOptions& options) {
  // Everything the child needs is prepared before the fork: after it, only async-signal-safe
  // calls until exec.
  std::vector<std::string> environment;
  for (char** variable = environ; *variable != nullptr; ++variable) {
    const std::string entry = *variable;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const std::string& extra : options.environment) replaced = replaced || extra.substr(0, extra.find('=')) == name;
    if (!replaced) environment.push_back(entry);
  }
  for (const std::string& extra : options.environment) environment.push_back(extra);
  std::vector<char*> envp;
  for (std::string& entry : environment) envp.push_back(entry.data());
  envp.push_back(nullptr);
  std::vector<std::string> argumentCopies = arguments;
  std::vector<char*> argv;
  for (std::string& argument : argumentCopies) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const std::string directory = options.directory.string();

  winsize size{};
  size.ws_col = options.columns;
  size.ws_row = options.rows;
  size.ws_xpixel = options.pixelWidth;
  size.ws_ypixel = options.pixelHeight;
  int master = -1;
  const pid_t child = forkpty(&master, nullptr, nullptr, &size);
  if (child < 0) {
    ADD_FAILURE() << "forkpty failed";
    return {};
  }
  if (child == 0) {
    if (chdir(directory.c_str()) != 0) _exit(126);
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }

  TerminalRun run;
  const auto deadline = std::chrono::steady_clock::now() + options.timeout;
  char buffer[4096];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      run.timedOut = true;
      kill(child, SIGKILL);
      break;
    }
    pollfd wait{master, POLLIN, 0};
    const int ready = poll(&wait, 1, static_cast<int>(std::min<long long>(left, 100)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      if (options.onOutput) options.onOutput(child, run.output, master);
      continue;
    }
    const ssize_t got = read(master, buffer, sizeof buffer);
    if (got <= 0) break;  // EIO: the child's side is closed
    run.output.append(buffer, static_cast<size_t>(got));
    if (options.onOutput) options.onOutput(child, run.output, master);
  }
  int raw = 0;
  waitpid(child, &raw, 0);
  tcgetattr(master, &run.finalModes);
  close(master);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? 128 + WTERMSIG(raw) : -1;
  return run;
}

// The escape sequences in `text`, in order (ESC and what follows up to the sequence's end; a
// whole DCS/APC/OSC string for the picture protocols).
inline std::vector<std::string> escapeSequences(const std::string& text) {
  std::vector<std::string> sequences;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\033' || i + 1 >= text.size()) continue;
    size_t end = i + 1;
    const char kind = text[end];
    if (kind == '[') {  // CSI: parameters, then a final byte in @..~
      ++end;
      while (end < text.size() && !(text[end] >= '@' && text[end] <= '~')) ++end;
    } else if (kind == 'P' || kind == '_' || kind == ']') {  // strings, ended by ST or BEL
      ++end;
      while (end < text.size() && text[end] != '\a' && !(text[end] == '\033' && end + 1 < text.size() && text[end + 1] == '\\')) {
        ++end;
      }
      if (end < text.size() && text[end] == '\033') ++end;
    }
    sequences.push_back(text.substr(i, end - i + 1));
    i = end;
  }
  return sequences;
}

}  // namespace hillray::testing_support
