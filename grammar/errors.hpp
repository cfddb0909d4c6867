#pragma once
// What the grammar says when it cannot go on. Every rule that can raise (the R in must<R>
// and raise<R> in rules.hpp) has an error_message specialisation here; a rule without one
// does not compile, so no input can reach PEGTL's generic "parse error matching ..." text.

#include "grammar/ast.hpp"
#include "grammar/diagnostic.hpp"
#include "grammar/parse_state.hpp"
#include "grammar/rules.hpp"

#include <string_view>

namespace hillray::grammar {

// Where an error happened: the location, and the input from there to its end (to quote the
// offending token).
struct ErrorSite {
  SourceLocation location;
  std::string_view rest;
};

Diagnostic missingArgumentError(const ErrorSite& site, std::string_view keyword, int arity,
                                std::string_view parameters);
Diagnostic notAStatementError(const ErrorSite& site, const ParseState& state);
Diagnostic unclosedBlockError(const ErrorSite& site, const ParseState& state);
Diagnostic unmatchedCloseBraceError(const ErrorSite& site);
Diagnostic missingNameError(const ErrorSite& site, std::string_view keyword,
                            std::string_view usage);
Diagnostic missingOpenBraceError(const ErrorSite& site, std::string_view after,
                                 std::string_view usage);
Diagnostic unknownCameraSettingError(const ErrorSite& site, const ParseState& state);

template <typename Rule>
struct error_message {
  static_assert(sizeof(Rule) == 0, "a rule in must<> or raise<> has no error message");
};

template <ast::Keyword K>
struct error_message<argument<K>> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    const auto& info = ast::keywordTableEntry(K);
    return missingArgumentError(site, info.spelling, info.arity,
                                ast::keywordParameters[static_cast<std::size_t>(K)]);
  }
};

template <ast::CameraField F>
struct error_message<camera_argument<F>> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    const auto& info = ast::cameraFieldTableEntry(F);
    return missingArgumentError(site, info.spelling, info.arity,
                                ast::cameraFieldParameters[static_cast<std::size_t>(F)]);
  }
};

template <>
struct error_message<not_a_statement> {
  static Diagnostic make(const ErrorSite& site, const ParseState& state) {
    return notAStatementError(site, state);
  }
};

template <>
struct error_message<unclosed_block> {
  static Diagnostic make(const ErrorSite& site, const ParseState& state) {
    return unclosedBlockError(site, state);
  }
};

template <>
struct error_message<unmatched_close_brace> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    return unmatchedCloseBraceError(site);
  }
};

template <>
struct error_message<definition_name> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    return missingNameError(site, "def", "def NAME { statements }");
  }
};

template <>
struct error_message<use_name> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    return missingNameError(site, "use", "use NAME");
  }
};

template <>
struct error_message<block_open<definition>> {
  static Diagnostic make(const ErrorSite& site, const ParseState& state) {
    return missingOpenBraceError(site, "def " + state.pendingDefinition.name,
                                 "def NAME { statements }");
  }
};

template <>
struct error_message<block_open<camera_statement>> {
  static Diagnostic make(const ErrorSite& site, const ParseState&) {
    return missingOpenBraceError(site, "camera",
                                 "camera { eye x y z  look x y z  up x y z  viewAngle degrees }");
  }
};

template <>
struct error_message<unknown_camera_setting> {
  static Diagnostic make(const ErrorSite& site, const ParseState& state) {
    return unknownCameraSettingError(site, state);
  }
};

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

template <typename Rule>
struct error_control : pegtl::normal<Rule> {
  template <typename ParseInput>
  [[noreturn]] static void raise(const ParseInput& in, ParseState& state) {
    throw SourceError(error_message<Rule>::make(siteOf(in, state), state));
  }
};

}  // namespace hillray::grammar
