#include "grammar/parser.hpp"

#include "grammar/actions.hpp"
#include "grammar/errors.hpp"
#include "grammar/parse_state.hpp"
#include "grammar/rules.hpp"

#include "platform/regular_file.hpp"

#include <iterator>
#include <memory>
#include <system_error>
#include <utility>

namespace hillray {

namespace {

// The UTF-8 encoding of U+FEFF, which some editors write at the start of a file to mark it
// as UTF-8. It is not part of the text: it is dropped, so columns count as the editor shows.
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

using Input = grammar::pegtl::memory_input<grammar::pegtl::tracking_mode::eager,
                                           grammar::pegtl::eol::lf_crlf>;

// Runs the grammar from `Rule` over `file`; throws SourceError with every error found, which
// shares the file (its other owner, the caller's program, is about to be destroyed).
template <typename Rule>
void runGrammar(const std::shared_ptr<const SourceFile>& file, grammar::ParseState& state) {
  state.file = file.get();
  // Eager tracking keeps line and column as it goes (lazy tracking would rescan from the
  // start for every location: quadratic). lf_crlf: both "\n" and "\r\n" end a line.
  Input input(file->text.data(), file->text.size(), file->name);
  std::vector<Diagnostic> errors;
  try {
    grammar::pegtl::parse<Rule, grammar::action, grammar::error_control>(input, state);
    errors = std::move(state.errors);
  } catch (const SourceError& failure) {
    // An UnrecoverableError, or an error outside any statement: after those recovered from.
    errors = std::move(state.errors);
    errors.insert(errors.end(), failure.diagnostics().begin(), failure.diagnostics().end());
  } catch (const grammar::pegtl::parse_error& failure) {
    // Not expected: every raise in the grammar goes through error_control. Kept so that a
    // future rule without a message still gives a located SourceError, never a crash.
    errors = std::move(state.errors);
    Diagnostic diagnostic;
    if (!failure.positions().empty()) {
      const auto& position = failure.positions().front();
      diagnostic.location = SourceLocation{file.get(), static_cast<std::uint32_t>(position.line),
                                           static_cast<std::uint32_t>(position.column)};
    }
    diagnostic.message = std::string(failure.message());
    errors.push_back(std::move(diagnostic));
  }
  if (!errors.empty()) throw SourceError(std::move(errors), file);
}

std::shared_ptr<SourceFile> sourceFile(std::string text, std::string name) {
  if (std::string_view(text).substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.erase(0, kByteOrderMark.size());
  }
  return std::make_shared<SourceFile>(SourceFile{std::move(name), std::move(text), SourceKind::scene});
}

}  // namespace

ast::Program parseText(std::string text, std::string name) {
  ast::Program program;
  program.files.push_back(sourceFile(std::move(text), std::move(name)));
  grammar::ParseState state;
  runGrammar<grammar::program>(program.files.back(), state);
  program.statements = std::move(state.program);
  return program;
}

ParsedExpression parseExpressionText(std::string text, std::string name) {
  ParsedExpression parsed{sourceFile(std::move(text), std::move(name)), {}};
  grammar::ParseState state;
  runGrammar<grammar::value_text>(parsed.file, state);
  parsed.expression = state.popOperand();
  return parsed;
}

ast::Program parseFile(const std::filesystem::path& path) {
  // A FIFO, a device or a directory is refused by kind, without waiting on it
  // (platform/regular_file.hpp); the text is read to the end of the file, whatever size the
  // file claims (files of /proc claim 0).
  std::string text;
  try {
    const platform::RegularFile file(path);
    if (file.size() > maxSceneFileBytes) {
      throw SourceError(Diagnostic{Severity::error, {},
                                   "scene file '" + path.string() + "' is " + std::to_string(file.size()) +
                                       " bytes; hillray reads scene files of at most " +
                                       std::to_string(maxSceneFileBytes) + " bytes",
                                   {}});
    }
    text = file.readAll(maxSceneFileBytes);
  } catch (const platform::FileReadError& error) {
    throw SourceError(
        Diagnostic{Severity::error, {}, "cannot read scene file '" + path.string() + "': " + error.what(), {}});
  }
  return parseText(std::move(text), path.string());
}

}  // namespace hillray
