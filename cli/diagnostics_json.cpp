#include "cli/diagnostics_json.hpp"

#include "cli/json_writer.hpp"
#include "grammar/did_you_mean.hpp"
#include "grammar/error_text.hpp"

#include <string_view>

namespace hillray::cli {
namespace {

constexpr std::string_view kNotePrefix = "note: ";

// The column just past the token at the diagnostic's position (the token as messages quote it:
// a brace alone, else up to white space, a brace or a comment); the column itself at the end of
// a line.
std::uint32_t endColumn(const SourceLocation& location) {
  const std::string_view line = location.file->lineText(location.line);
  const std::size_t start = location.column == 0 ? 0 : location.column - 1;
  if (start >= line.size()) return location.column;
  return location.column +
         static_cast<std::uint32_t>(grammar::error_text::tokenAt(line.substr(start)).size());
}

void writeNotes(JsonWriter& json, const Diagnostic& diagnostic) {
  json.key("notes");
  json.beginArray();
  for (const std::string& note : diagnostic.notes) {
    std::string_view text = note;
    if (text.substr(0, kNotePrefix.size()) == kNotePrefix) text.remove_prefix(kNotePrefix.size());
    json.beginObject();
    json.field("message", text);
    json.endObject();
  }
  for (const ContextNote& note : diagnostic.context) {
    json.beginObject();
    json.field("message", contextNoteMessage(note));
    if (note.kind != ContextNote::Kind::omitted) {
      json.field("file", note.file);
      json.field("line", note.line);
      json.field("column", note.column);
    }
    json.endObject();
  }
  json.endArray();
}

void writeDiagnostic(JsonWriter& json, const Diagnostic& diagnostic) {
  const SourceLocation& where = diagnostic.location;
  const bool located = where.file != nullptr && where.line != 0;
  json.beginObject();
  json.field("severity", diagnostic.severity == Severity::warning ? "warning" : "error");
  json.key("file");
  if (where.file != nullptr) {
    json.value(where.file->name);
  } else {
    json.null();
  }
  json.key("line");
  located ? json.value(where.line) : json.null();
  json.key("column");
  located ? json.value(where.column) : json.null();
  json.key("end");
  if (located) {
    json.beginObject();
    json.field("line", where.line);
    json.field("column", endColumn(where));
    json.endObject();
  } else {
    json.null();
  }
  json.field("message", diagnostic.message);
  writeNotes(json, diagnostic);
  json.key("suggestion");
  if (const auto suggestion = suggestionInNotes(diagnostic.notes)) {
    json.value(*suggestion);
  } else {
    json.null();
  }
  json.endObject();
}

}  // namespace

std::string diagnosticsToJson(const std::vector<Diagnostic>& diagnostics) {
  JsonWriter json;
  unsigned errors = 0;
  unsigned warnings = 0;
  for (const Diagnostic& diagnostic : diagnostics) {
    (diagnostic.severity == Severity::warning ? warnings : errors) += 1;
  }
  json.beginObject();
  json.field("schema", "hillray-diagnostics/1");
  json.field("errors", errors);
  json.field("warnings", warnings);
  json.key("diagnostics");
  json.beginArray();
  for (const Diagnostic& diagnostic : diagnostics) writeDiagnostic(json, diagnostic);
  json.endArray();
  json.endObject();
  std::string text = json.take();
  text += '\n';
  return text;
}

}  // namespace hillray::cli
