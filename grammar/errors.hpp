#pragma once
// What the grammar says when it cannot go on. Every rule that can raise (the R in must<R>
// and raise<R> in rules*.hpp) has an error_message specialisation here; a rule without one
// does not compile, so no input can reach PEGTL's generic "parse error matching ..." text.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"
#include "grammar/keyword_table.hpp"
#include "grammar/parse_state.hpp"
#include "grammar/rules.hpp"

#include <string>
#include <string_view>

namespace hillray::grammar {

// Where an error happened: the location, and the input from there to its end (to quote the
// offending token).
struct ErrorSite {
  SourceLocation location;
  std::string_view rest;
};

// Usages that errors.cpp's functions quote too.
inline constexpr std::string_view polyhedronUsage = "polyhedron { face nx ny nz bx by bz ... }";
inline constexpr std::string_view pixmapUsage = "makePixmap INDEX FILE";

// ---- Statements (errors.cpp) ----
Diagnostic missingArgumentError(const ErrorSite& site, std::string_view keyword, int arity,
                                std::string_view parameters);
// "`repeat` expects <what>, found ..." for a single argument that is not a keyword's number.
Diagnostic missingValueError(const ErrorSite& site, std::string_view keyword,
                             std::string_view what, std::string_view usage);
Diagnostic notAStatementError(const ErrorSite& site, const ParseState& state);
Diagnostic unclosedBlockError(const ErrorSite& site, const ParseState& state);
Diagnostic unmatchedCloseBraceError(const ErrorSite& site);
Diagnostic missingNameError(const ErrorSite& site, std::string_view keyword,
                            std::string_view usage);
// A name that is declared (let, repeat, def parameter): a keyword there is its own error.
// `role` is "variable" or "parameter".
Diagnostic missingDeclaredNameError(const ErrorSite& site, std::string_view keyword,
                                    std::string_view role, std::string_view usage);
Diagnostic missingOpenBraceError(const ErrorSite& site, std::string_view after,
                                 std::string_view usage);
// "expected <expected> after <after>, found ..." with a usage note.
Diagnostic expectedAfterError(const ErrorSite& site, std::string_view expected,
                              std::string_view after, std::string_view usage);
Diagnostic unknownCameraSettingError(const ErrorSite& site, const ParseState& state);
Diagnostic unknownPolyhedronItemError(const ErrorSite& site, const ParseState& state);
Diagnostic missingFileNameError(const ErrorSite& site, std::string_view keyword,
                                bool quotedOnly, std::string_view usage);
// makePixmap's file; notes when the index read before looks like the file name.
Diagnostic missingPixmapFileError(const ErrorSite& site, const ParseState& state);
Diagnostic unterminatedStringError(const ErrorSite& site, const ParseState& state);

// Something after the one expression of a value (`-D NAME=VALUE`).
Diagnostic valueEndError(const ErrorSite& site);

// ---- Expressions (errors_expression.cpp) ----
// "expected an expression <after>, found ..."; at the end of the input inside parentheses,
// the unclosed `(` instead.
Diagnostic expectedExpressionError(const ErrorSite& site, const ParseState& state,
                                   std::string_view after);
// A `)` (or `,` or `)`, `expected`) that is not there: names the `(` it would close.
Diagnostic closingParenthesisError(const ErrorSite& site, const ParseState& state,
                                   std::string_view expected, std::string_view inside);
Diagnostic keywordAsNameError(const ErrorSite& site);
// "`(` opened here is never closed", at the innermost open `(` (there must be one).
Diagnostic unclosedParenthesisError(const ErrorSite& site, const ParseState& state);

// The primary template marks a rule without a message; error_control refuses to raise one.
template <typename Rule>
struct error_message {
  static constexpr bool missing = true;
};

template <typename Rule>
inline constexpr bool hasErrorMessage = !requires { error_message<Rule>::missing; };

// Shorthand for a message that needs only the site.
#define HILLRAY_ERROR_MESSAGE(RULE, ...)                                   \
  template <>                                                              \
  struct error_message<RULE> {                                             \
    static Diagnostic make(const ErrorSite& site, const ParseState& state) { \
      (void)state;                                                         \
      return __VA_ARGS__;                                                  \
    }                                                                      \
  }

// ---- Arguments ----------------------------------------------------------------------------

template <ast::Keyword K>
struct error_message<argument<K>> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    const auto& info = ast::keywordTableEntry(K);
    return missingArgumentError(site, info.spelling, info.arity, info.parameters);
  }
};

template <ast::CameraField F>
struct error_message<camera_argument<F>> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    const auto& info = ast::cameraFieldTableEntry(F);
    return missingArgumentError(site, info.spelling, info.arity, info.parameters);
  }
};

HILLRAY_ERROR_MESSAGE(face_argument, missingArgumentError(site, "face", 6, "nx ny nz bx by bz"));

// ---- Statement structure ------------------------------------------------------------------

HILLRAY_ERROR_MESSAGE(not_a_statement, notAStatementError(site, state));
HILLRAY_ERROR_MESSAGE(unclosed_block, unclosedBlockError(site, state));
HILLRAY_ERROR_MESSAGE(unmatched_close_brace, unmatchedCloseBraceError(site));

// ---- def, use -----------------------------------------------------------------------------

inline constexpr std::string_view defUsage = "def NAME { statements }  or  def NAME(a, b) { statements }";
inline constexpr std::string_view useUsage = "use NAME  or  use NAME(1, 2)";

HILLRAY_ERROR_MESSAGE(definition_name, missingNameError(site, "def", defUsage));
HILLRAY_ERROR_MESSAGE(parameter_name,
                      site.rest.empty()
                          ? unclosedParenthesisError(site, state)
                          : missingDeclaredNameError(site, "def " + state.pendingDefinition.name,
                                                     "parameter", defUsage));
HILLRAY_ERROR_MESSAGE(parameter_comma,
                      closingParenthesisError(site, state, "`,` or `)`",
                                              "the parameters of `def " +
                                                  state.pendingDefinition.name + "`"));
HILLRAY_ERROR_MESSAGE(block_open<definition>,
                      missingOpenBraceError(site, "def " + state.pendingDefinition.name, defUsage));
HILLRAY_ERROR_MESSAGE(use_name, missingNameError(site, "use", useUsage));

// ---- let ----------------------------------------------------------------------------------

inline constexpr std::string_view letUsage = "let NAME = EXPRESSION";

HILLRAY_ERROR_MESSAGE(let_name, missingDeclaredNameError(site, "let", "variable", letUsage));
HILLRAY_ERROR_MESSAGE(let_equals,
                      expectedAfterError(site, "`=`", "`let " + state.pendingName + "`", letUsage));
HILLRAY_ERROR_MESSAGE(let_value, expectedExpressionError(site, state, "after `=`"));
HILLRAY_ERROR_MESSAGE(value_end, valueEndError(site));

// ---- repeat -------------------------------------------------------------------------------

inline constexpr std::string_view repeatUsage = "repeat NAME from A to B [step S] { statements }";

HILLRAY_ERROR_MESSAGE(repeat_variable,
                      missingDeclaredNameError(site, "repeat", "variable", repeatUsage));
HILLRAY_ERROR_MESSAGE(repeat_from,
                      expectedAfterError(site, "`from`", "`repeat " + state.pendingRepeat.variable + "`",
                                         repeatUsage));
HILLRAY_ERROR_MESSAGE(repeat_from_value,
                      missingValueError(site, "repeat", "a number after `from`", repeatUsage));
HILLRAY_ERROR_MESSAGE(repeat_to,
                      expectedAfterError(site, "`to`", "the start value of `repeat`", repeatUsage));
HILLRAY_ERROR_MESSAGE(repeat_to_value,
                      missingValueError(site, "repeat", "a number after `to`", repeatUsage));
HILLRAY_ERROR_MESSAGE(repeat_step_value,
                      missingValueError(site, "repeat", "a number after `step`", repeatUsage));
HILLRAY_ERROR_MESSAGE(block_open<repeat_statement>,
                      state.pendingRepeatHasStep
                          ? missingOpenBraceError(site, "repeat ... step", repeatUsage)
                          : expectedAfterError(site, "`step` or `{`", "the end value of `repeat`",
                                               repeatUsage));

// ---- if / else ----------------------------------------------------------------------------

inline constexpr std::string_view ifUsage =
    "if (CONDITION) { statements } [else if (CONDITION) { ... }] [else { statements }]";

HILLRAY_ERROR_MESSAGE(if_open, expectedAfterError(site, "`(`", "`if`", ifUsage));
HILLRAY_ERROR_MESSAGE(condition, expectedExpressionError(site, state, "after `if (`"));
HILLRAY_ERROR_MESSAGE(if_close, closingParenthesisError(site, state, "`)`", "the condition of `if`"));
HILLRAY_ERROR_MESSAGE(block_open<if_statement>,
                      missingOpenBraceError(site, "if (...)", ifUsage));
HILLRAY_ERROR_MESSAGE(block_open<else_tag>,
                      expectedAfterError(site, "`{` or `if`", "`else`", ifUsage));

// ---- include, mesh, extrude, makePixmap ------------------------------------------------------------

HILLRAY_ERROR_MESSAGE(include_path,
                      missingFileNameError(site, "include", true, "include \"file.sdl\""));
HILLRAY_ERROR_MESSAGE(mesh_path,
                      missingFileNameError(site, "mesh", false, "mesh FILE  or  mesh \"FILE\""));
HILLRAY_ERROR_MESSAGE(extrude_path,
                      missingFileNameError(site, "extrude", false,
                                           "extrude FILE  or  extrude \"FILE\""));
HILLRAY_ERROR_MESSAGE(pixmap_index,
                      missingValueError(site, "makePixmap", "a pixmap index", pixmapUsage));
HILLRAY_ERROR_MESSAGE(pixmap_path, missingPixmapFileError(site, state));
HILLRAY_ERROR_MESSAGE(background_image_path,
                      missingFileNameError(site, "backgroundImage", false,
                                           "backgroundImage FILE  or  backgroundImage \"FILE\""));
HILLRAY_ERROR_MESSAGE(string_close, unterminatedStringError(site, state));

// ---- Blocks of settings -------------------------------------------------------------------

HILLRAY_ERROR_MESSAGE(block_open<polyhedron_statement>,
                      missingOpenBraceError(site, "polyhedron", polyhedronUsage));
HILLRAY_ERROR_MESSAGE(unknown_polyhedron_item, unknownPolyhedronItemError(site, state));
HILLRAY_ERROR_MESSAGE(block_open<camera_statement>,
                      missingOpenBraceError(site, "camera",
                                            "camera { eye x y z  look x y z  up x y z  viewAngle degrees }"));
HILLRAY_ERROR_MESSAGE(unknown_camera_setting, unknownCameraSettingError(site, state));

// Not reachable (boolean_head looked ahead for the `{`), but block<> has a must<>.
template <ast::BooleanOperation Op>
struct error_message<block_open<boolean_block<Op>>> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    return missingOpenBraceError(site, ast::keywordTableEntry(ast::booleanKeyword(Op)).spelling,
                                 "union { objects }");
  }
};

// ---- Expressions --------------------------------------------------------------------------

template <typename Level>
struct error_message<right_operand<Level>> {
  static Diagnostic make(const ErrorSite& site, const ParseState& state) {
    const std::string after =
        state.operators.empty() ? std::string()
                                : "after `" + std::string(state.operators.back().spelling) + "`";
    return expectedExpressionError(site, state, after);
  }
};

HILLRAY_ERROR_MESSAGE(expression, expectedExpressionError(site, state, "after `(`"));
HILLRAY_ERROR_MESSAGE(paren_close, closingParenthesisError(site, state, "`)`", ""));
HILLRAY_ERROR_MESSAGE(keyword_as_name, keywordAsNameError(site));
HILLRAY_ERROR_MESSAGE(list_item<call_tag>, expectedExpressionError(site, state, "in the call"));
HILLRAY_ERROR_MESSAGE(list_comma<call_tag>,
                      closingParenthesisError(site, state, "`,` or `)`",
                                              "the call of `" + state.calls.back().function + "`"));
HILLRAY_ERROR_MESSAGE(list_item<use_tag>,
                      expectedExpressionError(site, state, "in the arguments of `use`"));
HILLRAY_ERROR_MESSAGE(list_comma<use_tag>,
                      closingParenthesisError(site, state, "`,` or `)`",
                                              "the arguments of `use " + state.pendingName + "`"));

#undef HILLRAY_ERROR_MESSAGE

// Where the caret goes for an error at the end of the input: just after the last byte that
// is not white space, rather than on an empty line after it.
SourceLocation endOfInputLocation(const SourceFile& file);

// The site of an error at the input's current position.
template <typename ParseInput>
ErrorSite siteOf(const ParseInput& in, const ParseState& state) {
  const auto& at = in.iterator();
  ErrorSite site{SourceLocation{state.file, static_cast<std::uint32_t>(at.line),
                                static_cast<std::uint32_t>(at.column)},
                 std::string_view(in.current(), static_cast<std::size_t>(in.end() - in.current()))};
  if (site.rest.empty()) site.location = endOfInputLocation(*state.file);
  return site;
}

// A curly quote in the token at the site: a note saying to use straight quotes.
void addCurlyQuoteNote(Diagnostic& diagnostic, const ErrorSite& site);

template <typename Rule>
struct error_control : pegtl::normal<Rule> {
  template <typename ParseInput>
  [[noreturn]] static void raise(const ParseInput& in, ParseState& state) {
    static_assert(hasErrorMessage<Rule>, "a rule in must<> or raise<> has no error message");
    const ErrorSite site = siteOf(in, state);
    Diagnostic diagnostic = error_message<Rule>::make(site, state);
    addCurlyQuoteNote(diagnostic, site);
    throw SourceError(std::move(diagnostic));
  }

  // must<R> matches R without rewinding on failure (PEGTL's rewind_mode::dontcare, since it
  // raises anyway), which would put the caret after a partial match (`to` in `too`). A rule
  // with a message is therefore always matched so that it rewinds.
  template <pegtl::apply_mode A, pegtl::rewind_mode M, template <typename...> class Action,
            template <typename...> class Control, typename ParseInput, typename... States>
  [[nodiscard]] static bool match(ParseInput& in, States&&... st) {
    constexpr pegtl::rewind_mode mode =
        (hasErrorMessage<Rule> && M == pegtl::rewind_mode::dontcare) ? pegtl::rewind_mode::required
                                                                      : M;
    return pegtl::normal<Rule>::template match<A, mode, Action, Control>(in, st...);
  }
};

}  // namespace hillray::grammar
