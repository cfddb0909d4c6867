#include "interpreter/file_search.hpp"

#include "grammar/curly_quotes.hpp"
#include "grammar/diagnostic.hpp"

#include <cstdlib>

namespace hillray {

namespace fs = std::filesystem;

std::vector<fs::path> searchPath(const std::vector<fs::path>& includeDirectories) {
  std::vector<fs::path> directories = includeDirectories;
  if (const char* environment = std::getenv("HILLRAY_PATH")) {
    std::string entries = environment;
    size_t start = 0;
    while (start <= entries.size()) {
      const size_t end = std::min(entries.find(':', start), entries.size());
      if (end > start) directories.emplace_back(entries.substr(start, end - start));
      start = end + 1;
    }
  }
  return directories;
}

fs::path findFile(const std::string& name, const fs::path& firstDirectory,
                  const std::vector<fs::path>& searchDirectories, const SourceLocation& where,
                  const std::string& what) {
  if (name.empty() || name.size() > maxFileNameBytes) {
    throw SourceError(Diagnostic{Severity::error, where,
                                 what + " name is " + (name.empty() ? "empty" : "longer than " +
                                     std::to_string(maxFileNameBytes) + " bytes"), {}});
  }
  if (name.find('\0') != std::string::npos) {
    throw SourceError(Diagnostic{Severity::error, where, what + " name contains a NUL byte", {}});
  }
  const fs::path written(name);
  std::vector<fs::path> candidates;
  if (written.is_absolute()) {
    candidates.push_back(written);
  } else {
    candidates.push_back(firstDirectory / written);
    for (const fs::path& directory : searchDirectories) candidates.push_back(directory / written);
  }
  for (const fs::path& candidate : candidates) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate;
  }
  std::vector<std::string> notes;
  for (const fs::path& candidate : candidates) notes.push_back("note: looked for " + candidate.string());
  if (!written.is_absolute()) {
    notes.push_back("note: add directories to search with -I DIR or HILLRAY_PATH=DIR1:DIR2");
  }
  if (auto note = curlyQuoteNote(name)) notes.push_back(std::move(*note));
  throw SourceError(Diagnostic{Severity::error, where, what + " `" + name + "` not found", std::move(notes)});
}

}  // namespace hillray
