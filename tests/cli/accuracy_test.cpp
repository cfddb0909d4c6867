// `hillray accuracy`: the files it writes, and that supersampling lowers the error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, separator);) fields.push_back(field);
  return fields;
}

TEST(AccuracyCommand, WritesTableWhereSupersamplingLowersTheError) {
  const fs::path directory =
      fs::temp_directory_path() / ("hillray-accuracy-test-" + std::to_string(getpid()));
  fs::create_directories(directory);
  // A cube and a sphere against the black background: silhouettes everywhere.
  std::ofstream(directory / "edges.sdl") << "camera { eye 0 0 6 look 0 0 0 }\n"
                                            "light 4 5 6 1 1 1\n"
                                            "push translate -1.5 0 0 cube pop\n"
                                            "push translate 1.5 0 0 sphere pop\n";
  const std::string command = "cd '" + directory.string() + "' && '" HILLRAY_BINARY
                              "' accuracy edges.sdl -o out --width 24 --height 18 --runs 1 "
                              "--reference-samples 8 --time-budget 10 --no-povray >stdout.txt 2>stderr.txt";
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << readFile(directory / "stderr.txt");

  std::istringstream csv(readFile(directory / "out/accuracy.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("method,setting,samples_per_pixel,seconds,rmse,psnr,max_error,share_off",
                         0),
            0u)
      << header;
  std::map<std::string, double> rmse;  // "method setting" -> RMSE
  std::map<std::string, double> samples;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) {
    const std::vector<std::string> fields = split(line, ',');
    ASSERT_GE(fields.size(), 8u) << line;
    ++rows;
    const std::string key = fields[0] + " " + fields[1];
    EXPECT_EQ(rmse.count(key), 0u) << "one row per method and setting: " << key;
    samples[key] = std::stod(fields[2]);
    rmse[key] = std::stod(fields[4]);
  }
  ASSERT_EQ(rmse.count("none -"), 1u);
  for (const char* grid : {"grid n=2", "grid n=3", "grid n=4"}) ASSERT_EQ(rmse.count(grid), 1u);
  EXPECT_GE(rows, 4);
  EXPECT_DOUBLE_EQ(samples["none -"], 1.0);
  EXPECT_DOUBLE_EQ(samples["grid n=4"], 16.0);
  EXPECT_GT(rmse["none -"], 0.0);
  EXPECT_LT(rmse["grid n=2"], rmse["none -"]);
  EXPECT_LT(rmse["grid n=4"], rmse["grid n=2"]);

  const std::string md = readFile(directory / "out/accuracy.md");
  EXPECT_NE(md.find("| method | setting |"), std::string::npos) << md;
  EXPECT_NE(md.find("| grid | n=4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Best settings"), std::string::npos) << md;
  // The plot is there, or accuracy.md says why not.
  EXPECT_TRUE(fs::exists(directory / "out/accuracy.png") ||
              md.find("The plot (accuracy.png) was not made") != std::string::npos);
  const std::string out = readFile(directory / "stdout.txt");
  EXPECT_NE(out.find("target RMSE"), std::string::npos) << out;
  EXPECT_NE(out.find("time budget"), std::string::npos) << out;
  // No temporary files are left behind.
  for (const auto& entry : fs::directory_iterator(directory / "out")) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
  fs::remove_all(directory);
}

}  // namespace
