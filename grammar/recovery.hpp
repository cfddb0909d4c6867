#pragma once
// Error recovery: the parser reports every error in a file, up to maxReportedErrors, instead
// of stopping at the first.
//
// Each statement (at the top level and in every block of statements) is parsed inside
// recover_statement. When it raises an error, the error is recorded (ParseState::errors), what
// the statement left on the parse state is dropped (ParseState::restore) and parsing resumes
// at resumePoint: the next line whose first word starts a statement, or the `}` that closes
// the block the statement is in, whichever comes first, skipping braced blocks the failed
// statement opened. The statement is then as good as absent: no AST is returned from a file
// with errors, so what was skipped never runs.
//
// The end of the input inside a block is an error of the statement that opened the block,
// which resumes at the end: so each block left open is reported. Two things end the parse
// (UnrecoverableError): more than maxReportedErrors errors, and an error at a point from
// which resuming would not move forward.

#include "grammar/diagnostic.hpp"
#include "grammar/parse_state.hpp"

#include <tao/pegtl.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hillray::grammar {

inline constexpr std::size_t maxReportedErrors = 20;

class UnrecoverableError : public SourceError {
 public:
  using SourceError::SourceError;
};

// Where parsing resumes after an error in the statement that starts at byte `statementStart`
// of `text` and failed at byte `errorAt` (clamped to at least statementStart). Braces are
// counted from the statement's start (outside comments and strings), so a block the statement
// opened is skipped whole. The result is:
// - before a `}` that closes the block the statement is in, found at or after errorAt (after
//   errorAt's token when the error is at the statement's start);
// - else before the first word on a line that is a statement keyword, outside any brace the
//   statement opened, after errorAt's token;
// - else the end of the text.
// A result equal to statementStart means there is no way forward.
std::size_t resumePoint(std::string_view text, std::size_t statementStart, std::size_t errorAt);

// The byte offset of 1-based (line, column) in `text`, scanning from byte `from`, which is at
// 1-based line `fromLine`; `from` itself if the position lies before it.
std::size_t byteOffsetOf(std::string_view text, std::size_t from, std::size_t fromLine,
                         std::uint32_t line, std::uint32_t column);

// Records `error` and returns where to resume, or throws UnrecoverableError (too many errors,
// or no way forward).
std::size_t recordAndResume(const SourceError& error, ParseState& state,
                            std::size_t statementStart, std::size_t statementLine);

// Matches Rule (a statement, or what raises for a statement position); on a SourceError it
// records the error, skips to resumePoint and succeeds. Analysed as seq<Rule>.
template <typename Rule>
struct recover_statement : tao::pegtl::seq<Rule> {
  template <tao::pegtl::apply_mode A, tao::pegtl::rewind_mode M,
            template <typename...> class Action, template <typename...> class Control,
            typename ParseInput>
  [[nodiscard]] static bool match(ParseInput& in, ParseState& state) {
    const auto start = in.iterator();
    const ParseState::Checkpoint checkpoint = state.checkpoint();
    try {
      return Control<Rule>::template match<A, M, Action, Control>(in, state);
    } catch (const UnrecoverableError&) {
      throw;
    } catch (const SourceError& error) {
      const std::size_t resume = recordAndResume(error, state, start.byte, start.line);
      state.restore(checkpoint);
      in.iterator() = start;
      in.bump(resume - start.byte);
      return true;
    }
  }
};

}  // namespace hillray::grammar
