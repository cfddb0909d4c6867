#pragma once
// The names a script has bound with `let`, `repeat` and def parameters, in nested scopes.
// Scoping is dynamic, like the rest of Hill's `use`: a definition's body sees the caller's
// names, plus its own parameters, which shadow them.
//
// Names given on the command line (`-D NAME=VALUE`, `clock` with --frames) are fixed in the
// outermost scope, the scope of the files' top level: a top-level `let` of such a name (the
// value the scene gives it when the command line does not) leaves it as given. In any inner
// scope a name is bound as usual, shadowing the fixed one.

#include "grammar/source.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hillray {

class Environment {
 public:
  Environment() { scopes_.emplace_back(); }

  // Binds (or rebinds) `name` in the innermost scope, unless that is the outermost scope and
  // the name is fixed there.
  void bind(const std::string& name, double value) {
    if (scopes_.size() == 1 && fixed_.count(name) != 0) return;
    scopes_.back()[name] = value;
  }

  // Binds `name` in the outermost scope and fixes it there (see above).
  void fix(const std::string& name, double value) {
    scopes_.front()[name] = value;
    fixed_.insert(name);
  }

  std::optional<double> lookup(const std::string& name) const {
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
      const auto it = scope->find(name);
      if (it != scope->end()) return it->second;
    }
    return std::nullopt;
  }

  // Every name visible now, for "did you mean" notes.
  std::vector<std::string> visibleNames() const {
    std::vector<std::string> names;
    for (const auto& scope : scopes_) {
      for (const auto& [name, value] : scope) names.push_back(name);
    }
    return names;
  }

  // A scope lasting as long as the guard: a block's body, a loop iteration, a `use`.
  class ScopeGuard {
   public:
    explicit ScopeGuard(Environment& environment) : environment_(environment) {
      environment_.scopes_.emplace_back();
    }
    ~ScopeGuard() { environment_.scopes_.pop_back(); }
    ScopeGuard(const ScopeGuard&) = delete;
    ScopeGuard& operator=(const ScopeGuard&) = delete;

   private:
    Environment& environment_;
  };

 private:
  std::vector<std::map<std::string, double, std::less<>>> scopes_;
  std::set<std::string, std::less<>> fixed_;
};

}  // namespace hillray
