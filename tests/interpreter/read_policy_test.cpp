// Which files a scene may read (interpreter/read_policy.hpp): every statement that names a file
// (interpreter/file_search.hpp: fileRoles) is held to the rule. A file outside the allowed
// directories is refused at the statement, without being opened, and nothing of it is shown;
// --allow-read and --io unrestricted let it be read; devices, FIFOs and directories are refused
// by kind wherever they are.

#include "grammar/parser.hpp"
#include "interpreter/file_search.hpp"
#include "interpreter/interpreter.hpp"
#include "interpreter/read_policy.hpp"
#include "tests/support/scratch_directory.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace hillray {
namespace {

namespace fs = std::filesystem;
using testing_support::ScratchDirectory;

// The hook for each statement that names a file: how a scene writes it with the name NAME, and
// a file the statement reads without error when it is allowed, holding `marker` (which must
// never be printed when it is refused). A statement added to fileRoles without an entry here
// fails EveryStatementThatNamesAFileIsCovered.
struct StatementExample {
  std::string statement;  // with NAME where the file name goes
  std::string fileName;   // the file it reads
  std::string content;    // a file it accepts, holding the marker
};

const std::string marker = "SECRET-MARKER-7d1f";

// A 1x1 24-bit BMP (a picture makePixmap and backgroundImage read), the marker after its pixels.
std::string pictureWithMarker() {
  std::string bmp = "BM";
  auto word = [&bmp](std::uint32_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) bmp.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
  };
  word(58, 4);  // file size (the pixels' end: the marker follows)
  word(0, 4);
  word(54, 4);  // pixel data offset
  word(40, 4);  // BITMAPINFOHEADER
  word(1, 4);
  word(1, 4);   // 1x1, bottom-up
  word(1, 2);   // planes
  word(24, 2);  // bits per pixel
  word(0, 4);   // uncompressed
  word(4, 4);   // image size: one row of 3 bytes padded to 4
  word(2835, 4);
  word(2835, 4);
  word(0, 4);
  word(0, 4);
  bmp += std::string("\x20\x40\x60\x00", 4);
  return bmp + marker + "\n";
}

const std::map<std::string, StatementExample, std::less<>> examples = {
    {"include", {"include \"NAME\"", "secret.sdl", "! " + marker + "\nsphere\n"}},
    {"mesh", {"mesh \"NAME\"", "secret.obj", "# " + marker + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}},
    {"makePixmap", {"makePixmap 1 \"NAME\"", "secret.bmp", pictureWithMarker()}},
    {"backgroundImage", {"backgroundImage \"NAME\"", "secret_backdrop.bmp", pictureWithMarker()}},
    {"extrude", {"extrude \"NAME\"", "secret.pts", "4\n0 0  1 0\n0 1  1 1\n! " + marker + "\n"}},
};

std::string withName(std::string statement, const std::string& name) {
  statement.replace(statement.find("NAME"), 4, name);
  return statement;
}

TEST(ReadPolicyTest, EveryStatementThatNamesAFileIsCovered) {
  for (const FileRole& role : fileRoles) {
    EXPECT_TRUE(examples.count(role.statement))
        << "`" << role.statement << "` names a file: add how to write it to `examples` in " << __FILE__;
  }
  EXPECT_EQ(examples.size(), fileRoles.size());
}

// A folder of scenes and, beside it, a folder the scenes may not read:
//   root/scenes/scene.sdl, root/scenes/lib/..., root/outside/secret.*
class ReadPolicyScenes : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(scenes());
    fs::create_directories(outside());
    for (const auto& [statement, example] : examples) write(outside() / example.fileName, example.content);
  }

  fs::path scenes() const { return root_.path() / "scenes"; }
  fs::path outside() const { return root_.path() / "outside"; }

  static void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
  }

  // Evaluates the scene file `scene`; returns the error's formatted text, or "" when it loads.
  static std::string errorOf(const fs::path& scene, const EvaluationOptions& options = {}) {
    try {
      const ast::Program program = parseFile(scene);
      evaluate(program, options);
    } catch (const SourceError& error) {
      return error.what();
    }
    return "";
  }

  // `text` as the scene's main file, evaluated; the error's formatted text, or "".
  std::string errorOfScene(const std::string& text, const EvaluationOptions& options = {}) const {
    write(scenes() / "scene.sdl", text);
    return errorOf(scenes() / "scene.sdl", options);
  }

  static EvaluationOptions allowing(const fs::path& directory) {
    EvaluationOptions options;
    options.readAccess.allowedDirectories = {directory};
    return options;
  }

  static EvaluationOptions unrestricted() {
    EvaluationOptions options;
    options.readAccess.unrestricted = true;
    return options;
  }

  // The refusal of `statement` at `where` ("scene.sdl:1:9"), and nothing of the file shown.
  static void expectRefused(const std::string& error, const std::string& statement, const std::string& where) {
    EXPECT_NE(error.find(where + ": error: `" + statement + "` may not read "), std::string::npos) << error;
    EXPECT_NE(error.find("it lies outside the directories a scene may read"), std::string::npos) << error;
    EXPECT_NE(error.find("--allow-read DIR"), std::string::npos) << error;
    EXPECT_EQ(error.find(marker), std::string::npos) << "the refused file's content was shown:\n" << error;
  }

  ScratchDirectory root_{"hillray-read-policy"};
};

// Where the name of `statement` starts on its line (1-based column): at its opening quote.
std::string column(const StatementExample& example) {
  return std::to_string(example.statement.find("NAME"));
}

TEST_F(ReadPolicyScenes, AnAbsolutePathOutsideIsRefusedAndAllowedWithAllowRead) {
  for (const auto& [statement, example] : examples) {
    SCOPED_TRACE(statement);
    const std::string scene = "light 1 1 1 1 1 1\n" + withName(example.statement, (outside() / example.fileName).string()) + "\n";
    expectRefused(errorOfScene(scene), statement, "scene.sdl:2:" + column(example));
    EXPECT_EQ(errorOfScene(scene, allowing(outside())), "");
    EXPECT_EQ(errorOfScene(scene, unrestricted()), "");
  }
}

TEST_F(ReadPolicyScenes, ADotDotEscapeIsRefusedAndAllowedWithAllowRead) {
  for (const auto& [statement, example] : examples) {
    SCOPED_TRACE(statement);
    // lib/ exists, so `lib/..` is the scenes folder and `../outside` is beside it.
    fs::create_directories(scenes() / "lib");
    const std::string scene = withName(example.statement, "lib/../../outside/" + example.fileName) + "\n";
    expectRefused(errorOfScene(scene), statement, "scene.sdl:1:" + column(example));
    EXPECT_EQ(errorOfScene(scene, allowing(outside())), "");
  }
}

TEST_F(ReadPolicyScenes, ASymbolicLinkInTheScenesFolderPointingOutsideIsRefused) {
  for (const auto& [statement, example] : examples) {
    SCOPED_TRACE(statement);
    const fs::path link = scenes() / ("innocent-" + example.fileName);
    fs::remove(link);
    fs::create_symlink(outside() / example.fileName, link);
    const std::string scene = withName(example.statement, link.filename().string()) + "\n";
    const std::string error = errorOfScene(scene);
    expectRefused(error, statement, "scene.sdl:1:" + column(example));
    EXPECT_NE(error.find("which resolves to " + (fs::canonical(outside()) / example.fileName).string()),
              std::string::npos)
        << error;
    EXPECT_EQ(errorOfScene(scene, allowing(outside())), "");
  }
  // A linked folder, and `..` after a link (which the kernel takes from the link's target).
  fs::create_directory_symlink(outside(), scenes() / "assets");
  fs::create_directories(outside() / "sub");
  fs::create_directory_symlink(outside() / "sub", scenes() / "sublink");
  for (const std::string name : {"assets/secret.sdl", "sublink/../secret.sdl"}) {
    SCOPED_TRACE(name);
    expectRefused(errorOfScene("include \"" + name + "\"\n"), "include", "scene.sdl:1:9");
  }
}

TEST_F(ReadPolicyScenes, AnEscapeThroughAnIncludeOfAnIncludeIsRefusedWhereItIsWritten) {
  // scene.sdl includes parts/walls.sdl, which includes parts/detail/trim.sdl, whose mesh name
  // climbs out of the whole tree: the error is located in trim.sdl, at the name.
  for (const auto& [statement, example] : examples) {
    SCOPED_TRACE(statement);
    write(scenes() / "parts" / "walls.sdl", "cube\ninclude \"detail/trim.sdl\"\n");
    write(scenes() / "parts" / "detail" / "trim.sdl",
          "sphere\n  " + withName(example.statement, "../../../outside/" + example.fileName) + "\n");
    const std::string scene = "include \"parts/walls.sdl\"\n";
    const std::string error = errorOfScene(scene);
    expectRefused(error, statement, "trim.sdl:2:" + std::to_string(2 + std::stoi(column(example))));
    EXPECT_EQ(errorOfScene(scene, allowing(outside())), "");
  }
}

TEST_F(ReadPolicyScenes, TheAllowedDirectoriesAreTheScenesTheSearchPathAndTheCurrentDirectory) {
  // -I directories and HILLRAY_PATH (both in EvaluationOptions::searchDirectories), each
  // through a name that is found there; a file in the current directory by absolute path.
  write(root_.path() / "library" / "chair.sdl", "cube\n");
  EvaluationOptions options;
  options.searchDirectories = {root_.path() / "library"};
  EXPECT_EQ(errorOfScene("include \"chair.sdl\"\n", options), "");
  const fs::path here = fs::current_path() / ("hillray-read-policy-" + std::to_string(::getpid()) + ".sdl");
  write(here, "cube\n");
  const std::string error = errorOfScene("include \"" + here.string() + "\"\n");
  fs::remove(here);
  EXPECT_EQ(error, "");
  // A scene reached through a linked folder may read beside its file (the folder is resolved).
  fs::create_directory_symlink(scenes(), root_.path() / "linked");
  write(scenes() / "table.sdl", "cube\n");
  write(scenes() / "main.sdl", "include \"table.sdl\"\n");
  EXPECT_EQ(errorOf(root_.path() / "linked" / "main.sdl"), "");
}

TEST_F(ReadPolicyScenes, DevicesFifosAndDirectoriesAreRefusedByKindWherever) {
  const fs::path fifo = scenes() / "pipe.sdl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(scenes() / "folder.obj");
  struct Case {
    std::string scene;
    std::string message;
  };
  const Case cases[] = {
      {"include \"pipe.sdl\"\n", "`include` may not read `pipe.sdl`: it is a FIFO, not a regular file"},
      {"mesh \"folder.obj\"\n", "`mesh` may not read `folder.obj`: it is a directory, not a regular file"},
      {"include \"/dev/zero\"\n", "`include` may not read `/dev/zero`: it is a character device, not a regular file"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scene);
    const std::string error = errorOfScene(c.scene, unrestricted());  // whatever the path
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
    EXPECT_NE(error.find("scene.sdl:1:"), std::string::npos) << error;
  }
  // The main file given as a FIFO is refused by kind, not waited on.
  try {
    parseFile(fifo);
    ADD_FAILURE() << "a FIFO was read as a scene";
  } catch (const SourceError& error) {
    EXPECT_EQ(error.diagnostic().message, "cannot read scene file '" + fifo.string() + "': it is a FIFO, not a regular file");
  }
}

TEST_F(ReadPolicyScenes, AnErrorInAMeshFileQuotesOnlyAShortWindowOfIt) {
  // A file allowed but not a mesh (say a private note beside the scene): its error shows the
  // 40 characters around the caret, not its line.
  const std::string line = "v 1 2 x " + marker + " and the rest of a long private line that goes on and on";
  write(scenes() / "notes.obj", line + "\n");
  const std::string error = errorOfScene("mesh notes.obj\n");
  ASSERT_NE(error.find("notes.obj:1:"), std::string::npos) << error;
  const std::size_t quoted = error.find('\n') + 1;
  const std::string shown = error.substr(quoted, error.find('\n', quoted) - quoted);
  EXPECT_LE(shown.size(), 40u + 3) << error;  // and "..." where it is cut
  EXPECT_EQ(error.find("goes on and on"), std::string::npos) << error;
}

TEST(ReadPolicy, ComparesWholeComponentsOfResolvedPaths) {
  ScratchDirectory root("hillray-read-policy-paths");
  fs::create_directories(root.path() / "ab");
  fs::create_directories(root.path() / "abc");
  const fs::path base = fs::canonical(root.path());
  const ReadPolicy policy = ReadPolicy::under({root.path() / "ab", root.path() / "missing"});
  ASSERT_EQ(policy.directories().size(), 1u);  // a directory that does not exist is left out
  EXPECT_TRUE(policy.mayRead(base / "ab"));
  EXPECT_TRUE(policy.mayRead(base / "ab" / "x" / "y.obj"));
  EXPECT_FALSE(policy.mayRead(base / "abc" / "y.obj"));
  EXPECT_FALSE(policy.mayRead(base));
  EXPECT_FALSE(policy.mayRead("/etc/passwd"));
  EXPECT_TRUE(ReadPolicy::unrestricted().mayRead("/etc/passwd"));
  EXPECT_EQ(resolvedPath(root.path() / "ab" / ".." / "abc" / "new" / ".." / "f"), base / "abc" / "f");
}

}  // namespace
}  // namespace hillray
