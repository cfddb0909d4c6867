#pragma once
// Ctrl-C (SIGINT) and SIGTERM as a request to stop, not a kill: while an InterruptScope lives,
// both only set a flag (the handler does nothing else, so no output is ever cut short in the
// middle of an escape sequence, and no lock is taken in a signal handler); the program polls
// the flag, stops at a point of its choosing, restores the terminal and exits.
//
// Scopes nest (the outermost installs the handlers and clears the flag, the outermost's end
// restores the handlers that were there before), so `watch` can hold one for its whole run
// and each render inside it one of its own, and a Ctrl-C during a render is seen by both.

namespace hillray::platform {

class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // True once SIGINT or SIGTERM arrived since the outermost scope began.
  bool requested() const;
  // The signal that asked (SIGINT or SIGTERM), 0 if none.
  int signal() const;
};

}  // namespace hillray::platform
