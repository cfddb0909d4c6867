#pragma once
// What the grammar's statement rules build: the actions of rules.hpp, filling a ParseState.
// Expressions are built by actions_expression.hpp; a statement takes its arguments from
// ParseState::operands when its last one has been read.

#include "grammar/actions_expression.hpp"
#include "grammar/diagnostic.hpp"
#include "grammar/keyword_table.hpp"
#include "grammar/parse_state.hpp"
#include "grammar/rules.hpp"

#include <algorithm>
#include <string>
#include <utility>

namespace hillray::grammar {

template <ast::Keyword K>
struct action<command<K>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(
        ast::Statement{ast::Command{K, locationOf(in, state), state.takeOperands()}});
  }
};

// ---- Blocks -------------------------------------------------------------------------------

// Every `{` counts against maxBlockNesting.
inline void openBlock(ParseState& state, OpenBlock block) {
  if (state.openBlocks.size() >= maxBlockNesting) {
    std::vector<std::string> notes{
        "note: the outermost open block is the `{` at line " +
        std::to_string(state.openBlocks.front().brace.line) + " (" +
        state.openBlocks.front().description + ")"};
    if (std::any_of(state.openBlocks.begin(), state.openBlocks.end(),
                    [](const OpenBlock& open) { return open.elseIf; })) {
      notes.push_back("note: each `else if` nests one level deeper");
    }
    throw SourceError(Diagnostic{Severity::error, block.brace,
                                 "blocks are nested too deeply (more than " +
                                     std::to_string(maxBlockNesting) + " levels of `{`)",
                                 std::move(notes)});
  }
  state.openBlocks.push_back(std::move(block));
}

// The innermost block is finished: its node becomes a statement of the block around it.
template <typename Node>
void closeBlock(ParseState& state) {
  Node finished = std::get<Node>(std::move(state.openBlocks.back().node));
  state.openBlocks.pop_back();
  state.currentStatements().push_back(ast::Statement{std::move(finished)});
}

// ---- def NAME [(a, b)] { ... } ------------------------------------------------------------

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

template <>
struct action<parameter_open> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.openParentheses.push_back(locationOf(in, state));
  }
};

template <>
struct action<parameter_close> {
  static void apply0(ParseState& state) { state.openParentheses.pop_back(); }
};

template <>
struct action<parameter_name> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    const SourceLocation where = locationOf(in, state);
    auto& parameters = state.pendingDefinition.parameters;
    for (const ast::Parameter& earlier : parameters) {
      if (earlier.name == in.string_view()) {
        throw SourceError(Diagnostic{
            Severity::error, where,
            "parameter `" + earlier.name + "` of `def " + state.pendingDefinition.name +
                "` is declared twice",
            {"note: first declared at line " + std::to_string(earlier.location.line) +
             ", column " + std::to_string(earlier.location.column)}});
      }
    }
    parameters.push_back(ast::Parameter{in.string(), where});
  }
};

template <>
struct action<block_open<definition>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    std::string description = "def " + state.pendingDefinition.name;
    openBlock(state, OpenBlock{locationOf(in, state), std::move(description),
                               std::move(state.pendingDefinition)});
    state.pendingDefinition = ast::Definition{};
  }
};

template <>
struct action<block_close<definition>> {
  static void apply0(ParseState& state) { closeBlock<ast::Definition>(state); }
};

// ---- use NAME [(args)] --------------------------------------------------------------------

template <>
struct action<use_name> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingName = in.string();
  }
};

template <>
struct action<list_open<use_tag>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.openParentheses.push_back(locationOf(in, state));
  }
};

template <>
struct action<list_close<use_tag>> {
  static void apply0(ParseState& state) { state.openParentheses.pop_back(); }
};

template <>
struct action<use_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(ast::Statement{
        ast::Use{std::move(state.pendingName), locationOf(in, state), state.takeOperands()}});
    state.pendingName.clear();
  }
};

// ---- let NAME = EXPR ----------------------------------------------------------------------

template <>
struct action<let_name> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingName = in.string();
    state.pendingNameLocation = locationOf(in, state);
  }
};

template <>
struct action<let_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(
        ast::Statement{ast::Let{std::move(state.pendingName), locationOf(in, state),
                                state.pendingNameLocation, state.popOperand()}});
    state.pendingName.clear();
  }
};

// ---- repeat NAME from A to B [step S] { ... } ---------------------------------------------

template <>
struct action<repeat_keyword> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingRepeat = ast::Repeat{};
    state.pendingRepeat.location = locationOf(in, state);
    state.pendingRepeatHasStep = false;
  }
};

template <>
struct action<repeat_variable> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingRepeat.variable = in.string();
    state.pendingRepeat.variableLocation = locationOf(in, state);
  }
};

template <>
struct action<repeat_step> {
  static void apply0(ParseState& state) { state.pendingRepeatHasStep = true; }
};

template <>
struct action<block_open<repeat_statement>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    ast::Repeat& repeat = state.pendingRepeat;
    if (state.pendingRepeatHasStep) repeat.step = state.popOperand();
    repeat.to = state.popOperand();
    repeat.from = state.popOperand();
    std::string description = "repeat " + repeat.variable;
    openBlock(state, OpenBlock{locationOf(in, state), std::move(description), std::move(repeat)});
    state.pendingRepeat = ast::Repeat{};
  }
};

template <>
struct action<block_close<repeat_statement>> {
  static void apply0(ParseState& state) { closeBlock<ast::Repeat>(state); }
};

// ---- if / else if / else ------------------------------------------------------------------
// Each If stays open (on openBlocks) from its `{` to the end of the whole statement, since an
// `else` may follow its `}`; an `else if` is pushed above the If it belongs to.

template <>
struct action<if_keyword> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.keywordLocation = locationOf(in, state);
    state.pendingElseIf = false;
  }
};

template <>
struct action<else_if_keyword> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.keywordLocation = locationOf(in, state);
    state.pendingElseIf = true;
  }
};

template <>
struct action<if_open> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.openParentheses.push_back(locationOf(in, state));
  }
};

template <>
struct action<if_close> {
  static void apply0(ParseState& state) { state.openParentheses.pop_back(); }
};

template <>
struct action<block_open<if_statement>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    ast::If conditional{state.keywordLocation, state.popOperand(), {}, {}};
    OpenBlock block{locationOf(in, state), state.pendingElseIf ? "else if" : "if",
                    std::move(conditional)};
    block.elseIf = state.pendingElseIf;
    openBlock(state, std::move(block));
  }
};

template <>
struct action<block_close<if_statement>> {
  static void apply0(ParseState&) {}  // stays open: an `else` may follow
};

template <>
struct action<block_open<else_tag>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    OpenBlock& open = state.openBlocks.back();  // the innermost If of the statement
    open.brace = locationOf(in, state);
    open.description = "else";
    open.ifPart = IfPart::otherwise;
  }
};

template <>
struct action<block_close<else_tag>> {
  static void apply0(ParseState&) {}
};

template <>
struct action<if_statement> {
  static void apply0(ParseState& state) {
    while (state.openBlocks.back().elseIf) {
      ast::If link = std::get<ast::If>(std::move(state.openBlocks.back().node));
      state.openBlocks.pop_back();
      std::get<ast::If>(state.openBlocks.back().node)
          .elseBody.push_back(ast::Statement{std::move(link)});
    }
    closeBlock<ast::If>(state);
  }
};

// ---- include, mesh, extrude, makePixmap ------------------------------------------------------------

template <>
struct action<string_open> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingPathLocation = locationOf(in, state);
  }
};

template <>
struct action<string_body> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    const std::string_view raw = in.string_view();
    std::string text;
    text.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '\\' && i + 1 < raw.size() && (raw[i + 1] == '"' || raw[i + 1] == '\\')) ++i;
      text += raw[i];
    }
    state.pendingPath = std::move(text);
  }
};

template <>
struct action<bare_file_name> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.pendingPathLocation = locationOf(in, state);
    state.pendingPath = in.string();
  }
};

template <>
struct action<include_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(ast::Statement{ast::Include{
        std::move(state.pendingPath), locationOf(in, state), state.pendingPathLocation}});
  }
};

template <>
struct action<mesh_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(ast::Statement{ast::Mesh{
        std::move(state.pendingPath), locationOf(in, state), state.pendingPathLocation}});
  }
};

template <>
struct action<extrude_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(ast::Statement{ast::Extrude{
        std::move(state.pendingPath), locationOf(in, state), state.pendingPathLocation}});
  }
};

template <>
struct action<pixmap_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(
        ast::Statement{ast::MakePixmap{state.popOperand(), std::move(state.pendingPath),
                                       locationOf(in, state), state.pendingPathLocation}});
  }
};

template <>
struct action<background_image_statement> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.currentStatements().push_back(ast::Statement{ast::BackgroundImage{
        std::move(state.pendingPath), locationOf(in, state), state.pendingPathLocation}});
  }
};

// ---- polyhedron { face ... } --------------------------------------------------------------

template <>
struct action<polyhedron_keyword> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.keywordLocation = locationOf(in, state);
  }
};

template <>
struct action<block_open<polyhedron_statement>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    openBlock(state, OpenBlock{locationOf(in, state), "polyhedron",
                               ast::Polyhedron{state.keywordLocation, {}}});
  }
};

template <>
struct action<polyhedron_face> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    std::get<ast::Polyhedron>(state.openBlocks.back().node)
        .faces.push_back(ast::PolyhedronFace{locationOf(in, state), state.takeOperands()});
  }
};

template <>
struct action<block_close<polyhedron_statement>> {
  static void apply0(ParseState& state) { closeBlock<ast::Polyhedron>(state); }
};

// ---- union { ... } and the other braced Booleans ------------------------------------------

template <ast::BooleanOperation Op>
struct action<boolean_head<Op>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.keywordLocation = locationOf(in, state);
  }
};

template <ast::BooleanOperation Op>
struct action<block_open<boolean_block<Op>>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    openBlock(state,
              OpenBlock{locationOf(in, state),
                        std::string(ast::keywordTableEntry(ast::booleanKeyword(Op)).spelling),
                        ast::BooleanBlock{Op, state.keywordLocation, {}}});
  }
};

template <ast::BooleanOperation Op>
struct action<block_close<boolean_block<Op>>> {
  static void apply0(ParseState& state) { closeBlock<ast::BooleanBlock>(state); }
};

// ---- camera { ... } -----------------------------------------------------------------------

template <>
struct action<camera_keyword> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    state.keywordLocation = locationOf(in, state);
  }
};

template <>
struct action<block_open<camera_statement>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    openBlock(state,
              OpenBlock{locationOf(in, state), "camera", ast::Camera{state.keywordLocation, {}}});
  }
};

template <ast::CameraField F>
struct action<camera_setting<F>> {
  template <typename ActionInput>
  static void apply(const ActionInput& in, ParseState& state) {
    std::get<ast::Camera>(state.openBlocks.back().node)
        .settings.push_back(ast::CameraSetting{F, locationOf(in, state), state.takeOperands()});
  }
};

template <>
struct action<block_close<camera_statement>> {
  static void apply0(ParseState& state) { closeBlock<ast::Camera>(state); }
};

}  // namespace hillray::grammar
