#include "cli/man_page.hpp"

#include "cli/exit_status.hpp"
#include "cli/render_job.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace hillray::cli {
namespace {

static_assert(exitInterrupted == interruptedExitStatus, "the exit status table says what render returns");

// CLI11's group of the options a command adds without naming one.
const std::string kDefaultGroup = "Options";

std::string upper(std::string text) {
  for (char& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

std::string bold(const std::string& text) { return "\\fB" + roffText(text) + "\\fR"; }
std::string italic(const std::string& text) { return "\\fI" + roffText(text) + "\\fR"; }

// A positional argument as the synopsis shows it: SCENE, IMAGES...
std::string argumentName(const CLI::Option& option) {
  return upper(option.get_name(true)) + (option.get_items_expected_max() > 1 ? "..." : "");
}

// What CLI11 says of an option's value, split: "INT:INT in [1 - 128]" -> "INT" and the
// validators ("INT in [1 - 128]", "{a,b}", "FILE", "DIR", "POSITIVE").
struct ValueType {
  std::string type;
  std::vector<std::string> checks;
};

ValueType valueType(const CLI::Option& option) {
  ValueType result;
  std::istringstream parts(option.get_type_name());
  std::string part;
  std::getline(parts, result.type, ':');
  while (std::getline(parts, part, ':')) result.checks.push_back(part);
  return result;
}

bool takesValue(const CLI::Option& option) { return option.get_expected_max() > 0; }

// The option's names and its value, as a .TP tag: \fB\-o\fR, \fB\-\-output\fR \fIOUTPUT\fR.
std::string optionTag(const CLI::Option& option) {
  std::string tag;
  for (const std::string& name : option.get_snames()) tag += (tag.empty() ? "" : ", ") + bold("-" + name);
  for (const std::string& name : option.get_lnames()) tag += (tag.empty() ? "" : ", ") + bold("--" + name);
  if (!takesValue(option)) return tag;
  const ValueType value = valueType(option);
  const bool file = std::find(value.checks.begin(), value.checks.end(), "FILE") != value.checks.end();
  const bool directory = std::find(value.checks.begin(), value.checks.end(), "DIR") != value.checks.end();
  const std::string name = file ? "FILE" : directory ? "DIR" : upper(option.get_lnames().empty() ? option.get_name() : option.get_lnames().front());
  return tag + " " + italic(name);
}

// What --help shows of an option besides its description, in words: the values it takes,
// its default, the options it needs or excludes, whether it may be repeated.
std::string optionNotes(const CLI::Option& option) {
  std::vector<std::string> notes;
  const std::string description = option.get_description();
  if (takesValue(option)) {
    for (const std::string& check : valueType(option).checks) {
      if (check.size() > 2 && check.front() == '{' && check.back() == '}') {
        // The choices, unless the description already names every one.
        std::vector<std::string> choices;
        std::istringstream list(check.substr(1, check.size() - 2));
        std::string choice;
        bool allNamed = true;
        while (std::getline(list, choice, ',')) {
          choices.push_back(choice);
          allNamed = allNamed && description.find(choice) != std::string::npos;
        }
        if (!allNamed) {
          std::string text = "one of ";
          for (std::size_t i = 0; i < choices.size(); ++i) {
            text += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
          }
          notes.push_back(text);
        }
      } else if (const std::size_t range = check.find(" in ["); range != std::string::npos) {
        // "INT in [1 - 128]" -> "from 1 to 128"
        std::string bounds = check.substr(range + 5);
        if (!bounds.empty() && bounds.back() == ']') bounds.pop_back();
        const std::size_t dash = bounds.find(" - ");
        if (dash != std::string::npos) notes.push_back(bounds.substr(0, dash) + " to " + bounds.substr(dash + 3));
      } else if (check == "POSITIVE") {
        notes.push_back("above 0");
      }
    }
    if (!option.get_default_str().empty()) notes.push_back("default " + option.get_default_str());
    if (option.get_items_expected_max() > 1 && !option.get_positional() &&
        description.find("repeatable") == std::string::npos) {
      notes.push_back("repeatable");
    }
  }
  for (const CLI::Option* needed : option.get_needs()) notes.push_back("needs " + needed->get_name());
  for (const CLI::Option* excluded : option.get_excludes()) notes.push_back("not with " + excluded->get_name());
  if (option.get_required() && !option.get_positional()) notes.push_back("required");
  if (notes.empty()) return "";
  std::string text = " [";
  for (std::size_t i = 0; i < notes.size(); ++i) text += (i == 0 ? "" : "; ") + notes[i];
  return text + "]";
}

void writeOption(std::ostream& out, const CLI::Option& option) {
  out << ".TP\n" << optionTag(option) << "\n" << roffText(option.get_description() + optionNotes(option)) << "\n";
}

// The options of `command` in `group`, positional arguments left out, and --help and
// --help-all (OPTIONS lists them once).
std::vector<const CLI::Option*> optionsIn(const CLI::App& command, const std::string& group) {
  const CLI::Option* help = command.get_help_ptr();
  const CLI::Option* helpAll = command.get_help_all_ptr();
  return command.get_options([&](const CLI::Option* option) {
    return option->get_group() == group && !option->get_positional() && option != help && option != helpAll;
  });
}

std::vector<const CLI::Option*> positionals(const CLI::App& command) {
  return command.get_options([](const CLI::Option* option) {
    return option->get_positional() && !option->get_group().empty();
  });
}

// The named groups of shared options: every group of a command but the default one.
std::vector<std::string> sharedGroups(const CLI::App& command) {
  std::vector<std::string> groups;
  for (const std::string& group : command.get_groups()) {
    if (group != kDefaultGroup && !group.empty() && !optionsIn(command, group).empty()) groups.push_back(group);
  }
  return groups;
}

// "hillray render [OPTIONS] SCENE", in roff.
std::string commandLine(const CLI::App& command) {
  std::string line = bold("hillray " + command.get_name()) + " [" + italic("OPTIONS") + "]";
  for (const CLI::Option* argument : positionals(command)) line += " " + italic(argumentName(*argument));
  return line;
}

// "a, b and c"
std::string listed(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  }
  return text;
}

std::string sentence(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  if (!text.empty() && text.back() != '.') text += '.';
  return text;
}

void writeSynopsis(std::ostream& out, const std::vector<const CLI::App*>& commands) {
  out << "[SYNOPSIS]\n";
  for (const CLI::App* command : commands) out << commandLine(*command) << "\n.br\n";
  out << bold("hillray") << " " << bold("--help") << " | " << bold("--help-all") << " | " << bold("--version")
      << "\n.br\n"
      << bold("hillray") << " " << italic("COMMAND") << " " << bold("--help") << "\n\n";
}

// The end of DESCRIPTION (the prose is hillray.h2m's [=DESCRIPTION]; help2man joins the two).
void writeCommands(std::ostream& out, const std::vector<const CLI::App*>& commands) {
  out << "[=DESCRIPTION]\n.SH COMMANDS\n";
  for (const CLI::App* command : commands) {
    out << ".SS \"" << commandLine(*command) << "\"\n" << roffText(sentence(command->get_description())) << "\n";
    for (const CLI::Option* argument : positionals(*command)) {
      out << ".TP\n" << italic(argumentName(*argument)) << "\n"
          << roffText(argument->get_description() + optionNotes(*argument)) << "\n";
    }
    for (const CLI::Option* option : optionsIn(*command, kDefaultGroup)) writeOption(out, *option);
    const std::vector<std::string> shared = sharedGroups(*command);
    if (!shared.empty()) {
      out << ".PP\nand the " << roffText(listed(shared)) << " options (" << bold("OPTIONS") << " below).\n";
    }
  }
  out << "\n";
}

void writeOptions(std::ostream& out, const CLI::App& app, const std::vector<const CLI::App*>& commands) {
  out << "[=OPTIONS]\n.SS \"Without a command\"\n";
  out << ".TP\n" << bold("-h") << ", " << bold("--help") << "\n"
      << roffText("print the commands and exit; after a command, that command's options") << "\n";
  const CLI::Option* help = app.get_help_ptr();
  for (const CLI::Option* option : app.get_options(
           [help](const CLI::Option* o) { return !o->get_group().empty() && o != help; })) {
    writeOption(out, *option);
  }
  // Each named group once, as the first command that has it defines it, with the commands
  // that take it.
  std::vector<std::string> written;
  for (const CLI::App* command : commands) {
    for (const std::string& group : sharedGroups(*command)) {
      if (std::find(written.begin(), written.end(), group) != written.end()) continue;
      written.push_back(group);
      std::vector<std::string> takers;
      for (const CLI::App* other : commands) {
        const std::vector<std::string> its = sharedGroups(*other);
        if (std::find(its.begin(), its.end(), group) != its.end()) takers.push_back(other->get_name());
      }
      out << ".SS \"" << roffText(group) << "\"\n" << roffText("Options of " + listed(takers) + ".") << "\n";
      for (const CLI::Option* option : optionsIn(*command, group)) writeOption(out, *option);
    }
  }
  out << "\n";
}

void writeExitStatus(std::ostream& out) {
  out << "[EXIT STATUS]\n";
  for (const ExitStatusMeaning& meaning : exitStatusMeanings) {
    out << ".TP\n" << bold(std::to_string(meaning.status)) << "\n" << roffText(meaning.meaning) << "\n";
  }
  out << "\n";
}

}  // namespace

std::string roffText(const std::string& text) {
  std::string result;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool lineStart = i == 0 || text[i - 1] == '\n';
    if (lineStart && (c == '.' || c == '\'')) result += "\\&";
    if (c == '\\') {
      result += "\\e";
    } else if (c == '-') {
      result += "\\-";
    } else {
      result += c;
    }
  }
  return result;
}

std::string manPageSections(const CLI::App& app) {
  const std::vector<const CLI::App*> commands = app.get_subcommands([](const CLI::App*) { return true; });
  std::ostringstream out;
  out << "Generated by `hillray " << manSectionsFlag << "` (cli/man_page.hpp): do not edit.\n\n";
  writeSynopsis(out, commands);
  writeCommands(out, commands);
  writeOptions(out, app, commands);
  writeExitStatus(out);
  return out.str();
}

}  // namespace hillray::cli
