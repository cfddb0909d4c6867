#pragma once
// What the grammar's rules build: the actions of rules.hpp, filling a ParseState.

#include "grammar/diagnostic.hpp"
#include "grammar/number_conversion.hpp"
#include "grammar/parse_state.hpp"
#include "grammar/rules.hpp"

#include <string>
#include <utility>

namespace hillray::grammar {

// The location of the start of an action's matched text.
template <typename ActionInput>
SourceLocation locationOf(const ActionInput& in, const ParseState& state) {
  const auto& at = in.iterator();
  return SourceLocation{state.file, static_cast<std::uint32_t>(at.line),
                        static_cast<std::uint32_t>(at.column)};
}

template <typename Rule>
struct action : pegtl::nothing<Rule> {};

template <>
struct action<number> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    const SourceLocation where = locationOf(in, state);
    const auto value = convertNumber(in.string_view());
    if (!value) {
      throw SourceError(Diagnostic{Severity::error, where,
                                   "number out of range: `" + in.string() +
                                       "` is too large for a double",
                                   {}});
    }
    state.numbers.push_back(ast::Number{*value, where});
  }
};

template <ast::Keyword K>
struct action<command<K>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    ast::Command command{K, locationOf(in, state), std::move(state.numbers)};
    state.numbers.clear();
    state.currentStatements().push_back(ast::Statement{std::move(command)});
  }
};

// ---- def NAME { ... } ---------------------------------------------------------------------

template <>
struct action<def_keyword> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingDefinition = ast::Definition{};
    state.pendingDefinition.location = locationOf(in, state);
  }
};

template <>
struct action<definition_name> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingDefinition.name = in.string();
    state.pendingDefinition.nameLocation = locationOf(in, state);
  }
};

// Every `{` counts against maxBlockNesting.
inline void openBlock(ParseState& state, SourceLocation brace, std::string description,
                      std::variant<ast::Definition, ast::Camera> node) {
  if (state.openBlocks.size() >= maxBlockNesting) {
    throw SourceError(Diagnostic{
        Severity::error, brace,
        "blocks are nested too deeply (more than " + std::to_string(maxBlockNesting) +
            " levels of `{`)",
        {"note: the outermost open block is the `{` at line " +
         std::to_string(state.openBlocks.front().brace.line) + " (" +
         state.openBlocks.front().description + ")"}});
  }
  state.openBlocks.push_back(OpenBlock{brace, std::move(description), std::move(node)});
}

template <>
struct action<block_open<definition>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    std::string description = "def " + state.pendingDefinition.name;
    openBlock(state, locationOf(in, state), std::move(description),
              std::move(state.pendingDefinition));
    state.pendingDefinition = ast::Definition{};
  }
};

template <>
struct action<block_close<definition>> {
  static void apply0(ParseState& state) {
    ast::Definition finished = std::get<ast::Definition>(std::move(state.openBlocks.back().node));
    state.openBlocks.pop_back();
    state.currentStatements().push_back(ast::Statement{std::move(finished)});
  }
};

// ---- use NAME -----------------------------------------------------------------------------

template <>
struct action<use_name> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingName = in.string();
  }
};

template <>
struct action<use_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(
        ast::Statement{ast::Use{std::move(state.pendingName), locationOf(in, state)}});
    state.pendingName.clear();
  }
};

// ---- camera { ... } -----------------------------------------------------------------------

template <>
struct action<camera_keyword> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingCameraLocation = locationOf(in, state);
  }
};

template <>
struct action<block_open<camera_statement>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    openBlock(state, locationOf(in, state), "camera",
              ast::Camera{state.pendingCameraLocation, {}});
  }
};

template <ast::CameraField F>
struct action<camera_setting<F>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    auto& camera = std::get<ast::Camera>(state.openBlocks.back().node);
    camera.settings.push_back(
        ast::CameraSetting{F, locationOf(in, state), std::move(state.numbers)});
    state.numbers.clear();
  }
};

template <>
struct action<block_close<camera_statement>> {
  static void apply0(ParseState& state) {
    ast::Camera finished = std::get<ast::Camera>(std::move(state.openBlocks.back().node));
    state.openBlocks.pop_back();
    state.currentStatements().push_back(ast::Statement{std::move(finished)});
  }
};

}  // namespace hillray::grammar
