// A scene's clouds.profiles as a user meets it: a missing or invalid table is one line on
// stderr, exit 2 and no image, before any GPU work; the shipped genera scene finds its table.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "run_command.h"

namespace {
namespace fs = std::filesystem;

fs::path out_dir() {
  const fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / "profile_cli";
  fs::create_directories(dir);
  return dir;
}

size_t line_count(const std::string& s) {
  return size_t(std::count(s.begin(), s.end(), '\n'));
}

void expect_refused(const std::string& args, const std::string& message) {
  const fs::path png = out_dir() / "never.png";
  fs::remove(png);
  CommandResult r =
      run_nimbus("render --width 32 --height 18 --frames 1 " + args + " --out " + png.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(line_count(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(png));
}

TEST(ProfileCli, MissingTableIsRefused) {
  expect_refused("--set clouds.profiles=no-such-table.json", "no-such-table.json");
}

TEST(ProfileCli, InvalidTableNamesTheField) {
  const fs::path table = out_dir() / "unsorted.json";
  std::ofstream(table) << R"({"genera": [{"name": "a", "type": 0, "points": [
    {"height": 0.5, "density": 0, "erosion": 1}, {"height": 0.2, "density": 1, "erosion": 1}]}]})";
  expect_refused("--set clouds.profiles=" + table.string(), "points[1]: heights must increase");
}

TEST(ProfileCli, ShippedGeneraSceneRenders) {
  const fs::path png = out_dir() / "genera.png";
  CommandResult r =
      run_nimbus("render --scene genera --width 32 --height 18 --frames 1 --out " + png.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(png));
}

}  // namespace
