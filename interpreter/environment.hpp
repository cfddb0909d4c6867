#pragma once
// The names a script has bound with `let`, `repeat` and def parameters, in nested scopes.
// Scoping is dynamic, like the rest of Hill's `use`: a definition's body sees the caller's
// names, plus its own parameters, which shadow them.

#include "grammar/source.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hillray {

class Environment {
 public:
  Environment() { scopes_.emplace_back(); }

  // Binds (or rebinds) `name` in the innermost scope.
  void bind(const std::string& name, double value) { scopes_.back()[name] = value; }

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
};

}  // namespace hillray
