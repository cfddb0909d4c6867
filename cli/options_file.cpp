#include "cli/options_file.hpp"

#include "cli/exit_status.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>

namespace hillray::cli {
namespace {

std::string_view trimmed(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r\f\v");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t\r\f\v");
  return text.substr(begin, end - begin + 1);
}

void expandInto(std::vector<std::string>& out, const std::vector<std::string>& arguments, int depth);

void expandFile(std::vector<std::string>& out, const std::string& name, int depth) {
  if (depth >= maxOptionsFileDepth) {
    throw UsageError("@" + name + ": options files nested more than " +
                     std::to_string(maxOptionsFileDepth) + " deep (does one name itself?)");
  }
  errno = 0;
  std::ifstream in(name);
  if (!in) {
    throw UsageError("cannot read options file '" + name + "': " +
                     std::strerror(errno != 0 ? errno : ENOENT));
  }
  std::vector<std::string> arguments;
  for (std::string raw; std::getline(in, raw);) {
    const std::string_view line = trimmed(raw);
    if (line.empty() || line.front() == '#') continue;
    if (line.front() != '-') {
      arguments.emplace_back(line);
      continue;
    }
    const auto space = line.find_first_of(" \t");
    if (space == std::string_view::npos) {
      arguments.emplace_back(line);
      continue;
    }
    arguments.emplace_back(line.substr(0, space));
    std::string_view value = trimmed(line.substr(space));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
      value = value.substr(1, value.size() - 2);
    }
    arguments.emplace_back(value);
  }
  if (in.bad()) throw UsageError("cannot read options file '" + name + "'");
  expandInto(out, arguments, depth + 1);
}

void expandInto(std::vector<std::string>& out, const std::vector<std::string>& arguments, int depth) {
  for (const std::string& argument : arguments) {
    if (argument.size() > 1 && argument.front() == '@') {
      expandFile(out, argument.substr(1), depth);
    } else {
      out.push_back(argument);
    }
  }
}

}  // namespace

std::vector<std::string> expandOptionsFiles(const std::vector<std::string>& arguments) {
  std::vector<std::string> out;
  expandInto(out, arguments, 0);
  return out;
}

}  // namespace hillray::cli
