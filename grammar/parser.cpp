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

ast::Program parseText(std::string text, std::string name) {
  ast::Program program;
  program.files.push_back(
      std::make_unique<SourceFile>(SourceFile{std::move(name), std::move(text), SourceKind::scene}));
  const SourceFile& file = *program.files.back();

  grammar::ParseState state;
  state.file = &file;
  // Eager tracking keeps line and column as it goes (lazy tracking would rescan from the
  // start for every location: quadratic). lf_crlf: both "\n" and "\r\n" end a line.
  grammar::pegtl::memory_input<grammar::pegtl::tracking_mode::eager,
                               grammar::pegtl::eol::lf_crlf>
      input(file.text.data(), file.text.size(), file.name);
  try {
    grammar::pegtl::parse<grammar::program, grammar::action, grammar::error_control>(input,
                                                                                      state);
  } catch (const SourceError& failure) {
    // The diagnostic points into the file, which the program owns and is about to destroy:
    // hand the file (same address) to the error instead.
    throw SourceError(failure.diagnostic(), std::shared_ptr<const SourceFile>(
                                                std::move(program.files.back())));
  } catch (const grammar::pegtl::parse_error& failure) {
    // Not expected: every raise in the grammar goes through error_control. Kept so that a
    // future rule without a message still gives a located SourceError, never a crash.
    Diagnostic diagnostic;
    if (!failure.positions().empty()) {
      const auto& position = failure.positions().front();
      diagnostic.location = SourceLocation{&file, static_cast<std::uint32_t>(position.line),
                                           static_cast<std::uint32_t>(position.column)};
    }
    diagnostic.message = std::string(failure.message());
    throw SourceError(std::move(diagnostic),
                      std::shared_ptr<const SourceFile>(std::move(program.files.back())));
  }
  program.statements = std::move(state.program);
  return program;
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
