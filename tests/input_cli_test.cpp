// Hostile input files and values through the `nimbus` executable: each is exit code 2 with one
// line naming the file or the option, within seconds (never a hang on a FIFO, never all memory
// on /dev/zero), and no output file. The noise cases start the GPU context (the noise folder is
// read after it), the rest fail before it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/image_writer.h"
#include "run_command.h"
#include "test_folder.h"
#include "vk/context.h"

namespace {
namespace fs = std::filesystem;

fs::path out_dir() {
  return fresh_test_folder("input_cli");
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
}

// Every hostile input the cases below name, made in `dir`.
void make_inputs(const fs::path& dir) {
  write_bytes(dir / "overflow.json", R"({"sun": {"elevation_deg": 1e309}})");
  write_bytes(dir / "dup.json", R"({"sun": {"elevation_deg": 5, "elevation_deg": 50}})");
  mkfifo((dir / "fifo.json").c_str(), 0600);
  fs::create_symlink(dir / "loop-b.json", dir / "loop-a.json");
  fs::create_symlink(dir / "loop-a.json", dir / "loop-b.json");
  fs::create_directories(dir / "noise-folder" / "base.nvol");
  fs::create_directories(dir / "noise-fifo");
  mkfifo((dir / "noise-fifo" / "base.nvol").c_str(), 0600);
  fs::create_directories(dir / "noise-huge");
  write_bytes(dir / "noise-huge" / "base.nvol", "");
  fs::resize_file(dir / "noise-huge" / "base.nvol", uint64_t(64) << 30);  // sparse
  // A weather PNG with one flipped bit in its pixel data, so IDAT's CRC is wrong.
  nimbus::write_png(dir / "broken.png", 4, 4, std::vector<uint8_t>(64, 200));
  std::string png = bytes_of(dir / "broken.png");
  png[png.find("IDAT") + 6] ^= 1;
  write_bytes(dir / "broken.png", png);
  write_bytes(dir / "crc.json", R"({"weather": {"image": "broken.png"}})");
  write_bytes(dir / "afile", "a file, not a folder");
}

struct BadInput {
  std::string name;
  std::string args;     // DIR: the test's folder; OUT: an output PNG that must not appear
  std::string message;  // part of the one-line error (DIR replaced too)
  std::string env = "";
};

// gtest names a failing case by this, not by the struct's bytes.
void PrintTo(const BadInput& input, std::ostream* os) {
  *os << input.name;
}

std::string with_paths(std::string text, const fs::path& dir) {
  for (size_t pos; (pos = text.find("DIR")) != std::string::npos;) text.replace(pos, 3, dir);
  for (size_t pos; (pos = text.find("OUT")) != std::string::npos;)
    text.replace(pos, 3, (dir / "never.png").string());
  return text;
}

class InputCli : public ::testing::TestWithParam<BadInput> {};

TEST_P(InputCli, ExitCode2OneLineNamingTheInputAndNoFile) {
  const fs::path dir = out_dir();
  make_inputs(dir);
  // Small and quick where today's code would render; `timeout`: a hang fails, it does not stall.
  const std::string command =
      GetParam().env + " timeout 60 " + NIMBUS_BINARY + " " + with_paths(GetParam().args, dir);
  CommandResult r = run_command(command);
  EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  const std::string message = with_paths(GetParam().message, dir);
  EXPECT_NE(r.output.find(message), std::string::npos)
      << "expected: " << message << "\ngot: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "never.png"));
}

const char* k_small = " --width 8 --height 8 --frames 1";

INSTANTIATE_TEST_SUITE_P(
    Cases, InputCli,
    ::testing::Values(
        BadInput{"scene_fifo", "render --scene DIR/fifo.json --out OUT",
                 "nimbus: scene file 'DIR/fifo.json' is a FIFO, not a regular file"},
        BadInput{"scene_device", "render --scene /dev/zero --out OUT",
                 "nimbus: scene file '/dev/zero' is a character device, not a regular file"},
        BadInput{"scene_symlink_loop", "render --scene DIR/loop-a.json --out OUT",
                 "nimbus: cannot open scene file 'DIR/loop-a.json': Too many levels of symbolic "
                 "links"},
        BadInput{"scene_number_overflow", "render --scene DIR/overflow.json --out OUT",
                 "nimbus: DIR/overflow.json: invalid JSON: number overflow parsing '1e309'"},
        BadInput{"scene_duplicate_key", "render --scene DIR/dup.json --out OUT",
                 "nimbus: DIR/dup.json: duplicate key 'sun.elevation_deg'"},
        BadInput{"scene_empty_name", std::string("render --scene '' --out OUT") + k_small,
                 "nimbus: --scene: the value is empty"},
        BadInput{"noise_empty_name", std::string("render --noise '' --out OUT") + k_small,
                 "nimbus: --noise: the value is empty"},
        BadInput{"noise_file_is_a_folder",
                 std::string("render --noise DIR/noise-folder --out OUT") + k_small,
                 "nimbus: noise file 'DIR/noise-folder/base.nvol' is a folder"},
        BadInput{"noise_file_fifo",
                 std::string("render --noise DIR/noise-fifo --out OUT") + k_small,
                 "nimbus: noise file 'DIR/noise-fifo/base.nvol' is a FIFO, not a regular file"},
        BadInput{"noise_file_huge",
                 std::string("render --noise DIR/noise-huge --out OUT") + k_small,
                 "nimbus: noise file 'DIR/noise-huge/base.nvol' is not a Nimbus noise file"},
        BadInput{"weather_png_broken_crc",
                 std::string("render --scene DIR/crc.json --out OUT") + k_small,
                 "nimbus: weather image 'DIR/broken.png' is damaged: chunk IDAT fails its CRC "
                 "check"},
        BadInput{"out_trailing_slash", "render --out DIR/frames/",
                 "nimbus: output 'DIR/frames/' ends in '/'; give a file name"},
        BadInput{"out_folder_is_a_file", "render --out DIR/afile/x.png",
                 "nimbus: output folder 'DIR/afile' is a file, not a folder"},
        BadInput{"out_empty", "render --out ''", "nimbus: --out: the value is empty"},
        BadInput{"width_not_a_number", "render --width abc --out OUT",
                 "nimbus: --width: 'abc' is not a whole number (1 to 16384)"},
        BadInput{"width_fraction", "render --width 1.5 --out OUT",
                 "nimbus: --width: '1.5' is not a whole number (1 to 16384)"},
        BadInput{"width_negative", "render --width -5 --out OUT",
                 "nimbus: --width: -5 is outside 1 to 16384"},
        BadInput{"frames_huge", "render --frames 99999999999999999999 --out OUT",
                 "nimbus: --frames: 99999999999999999999 is outside 1 to 100000"},
        BadInput{"demo_frames_not_a_number", "demo --frames many",
                 "nimbus: --frames: 'many' is not a whole number (0 to 4294967295)"},
        BadInput{"validation_env_not_a_switch", "devices",
                 "nimbus: NIMBUS_VALIDATION='maybe' is not a switch; use 1, true, yes, on or 0, "
                 "false, no, off",
                 "NIMBUS_VALIDATION=maybe"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

// NIMBUS_VALIDATION=false (or 0, no, off) means off; it used to mean on (anything but "0" did).
TEST(Environment, ValidationOffValuesMeanOff) {
  for (const char* off : {"false", "0", "no", "OFF"}) {
    setenv("NIMBUS_VALIDATION", off, 1);
    nimbus::Context context({});
    EXPECT_FALSE(context.validation_enabled()) << "NIMBUS_VALIDATION=" << off;
  }
  setenv("NIMBUS_VALIDATION", "yes", 1);
  EXPECT_TRUE(nimbus::Context({}).validation_enabled());
  setenv("NIMBUS_VALIDATION", "1", 1);  // as ctest sets it for every test
}

}  // namespace
