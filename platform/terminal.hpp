#pragma once
// The terminal a program writes to: whether a descriptor is one, its size, writing escape
// sequences whole, and asking it a question (a query such as Device Attributes, whose reply
// arrives on the terminal's input).

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace hillray::platform {

struct TerminalSize {
  int columns = 0;
  int rows = 0;
  int pixelWidth = 0;   // of the text area; 0 where the terminal does not say
  int pixelHeight = 0;
};

bool isTerminal(int fd);

// A terminal that takes no escape sequences: TERM unset, empty or "dumb" (an editor's shell
// buffer). Progress is still redrawn with a carriage return there, but nothing else is sent.
bool dumbTerminal();

// TIOCGWINSZ on `fd`; empty when `fd` is no terminal or the terminal gives no size.
std::optional<TerminalSize> terminalSize(int fd);

// The terminal's size on `fd`, else COLUMNS and LINES from the environment, else 80 x 24.
TerminalSize terminalSizeOrDefault(int fd);

// Writes all of `bytes` (looping over partial writes and EINTR), so that no escape sequence is
// ever left half-written. False if the descriptor failed (nothing more can be done about it).
bool writeAll(int fd, std::string_view bytes);

// Sends `query` to the controlling terminal and returns what it replies up to and including
// `terminator`, within `timeout`; empty when there is no reply in time. Only asks when stdin
// and stderr are both terminals and this process is in the terminal's foreground group (a
// background job touching the terminal's modes would be stopped); the terminal is put in
// non-canonical, no-echo mode only for the wait, and its modes are restored before returning.
std::string queryTerminal(std::string_view query, char terminator, std::chrono::milliseconds timeout);

}  // namespace hillray::platform
