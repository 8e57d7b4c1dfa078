// SIGINT and SIGTERM while `nimbus` writes a file: it exits 130 / 143 and leaves neither the
// temporary (NAME.tmp-PID) nor a partial file under the final name. To catch it mid-write every
// time, the test puts a FIFO where the temporary will be (it knows the pid before nimbus starts
// writing), reads the first bytes, so nimbus is blocked inside its write with the rest, and
// signals it then.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "spawn_command.h"
#include "test_folder.h"

namespace {
namespace fs = std::filesystem;

fs::path out_dir() {
  fs::path dir = fresh_test_folder("signal");
  fs::create_directories(dir / "out");
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// Starts `nimbus ARGS` writing `target`, waits until it is inside its write of `target`, sends
// `signal_number` and returns the exit code. The FIFO's buffer is one page, so any file of more
// than 4 KiB blocks the writer.
int interrupt_write(const std::string& args, const fs::path& target, int signal_number,
                    const fs::path& log) {
  Spawned nimbus = spawn_command(std::string(NIMBUS_BINARY) + " " + args, log.string());
  const fs::path fifo = target.string() + ".tmp-" + std::to_string(nimbus.pid);
  EXPECT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const int fd = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  EXPECT_GE(fd, 0);
  fcntl(fd, F_SETPIPE_SZ, 4096);
  char chunk[512];
  bool writing = false;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  while (!writing && !has_exited(nimbus) && std::chrono::steady_clock::now() < end) {
    writing = read(fd, chunk, sizeof chunk) > 0;
    if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_TRUE(writing) << "nimbus never wrote " << target << ": " << read_text(log);
  kill(nimbus.pid, signal_number);
  const int code = wait_for_exit(nimbus, std::chrono::seconds(60));
  close(fd);
  return code;
}

TEST(Signals, SigintDuringAPngWriteExits130AndLeavesNothing) {
  const fs::path dir = out_dir();
  const fs::path png = dir / "out" / "frame.png";
  const int code = interrupt_write(
      "render --width 160 --height 90 --frames 1 --out " + png.string(), png, SIGINT, dir / "log");
  EXPECT_EQ(code, 130) << read_text(dir / "log");
  EXPECT_EQ(listing(dir / "out"), std::vector<std::string>{}) << "a temporary or partial file";
}

TEST(Signals, SigtermDuringAnExrWriteExits143AndLeavesNothing) {
  const fs::path dir = out_dir();
  const fs::path exr = dir / "out" / "frame.exr";
  const int code = interrupt_write(
      "render --width 160 --height 90 --frames 1 --out " + exr.string(), exr, SIGTERM, dir / "log");
  EXPECT_EQ(code, 143) << read_text(dir / "log");
  EXPECT_EQ(listing(dir / "out"), std::vector<std::string>{});
}

TEST(Signals, SigtermDuringBakeNoiseExits143AndLeavesNothing) {
  const fs::path dir = out_dir();
  const fs::path base = dir / "out" / "base.nvol";
  const int code =
      interrupt_write("bake-noise --out " + (dir / "out").string(), base, SIGTERM, dir / "log");
  EXPECT_EQ(code, 143) << read_text(dir / "log");
  EXPECT_EQ(listing(dir / "out"), std::vector<std::string>{});
}

TEST(Signals, SigintDuringAProfileCsvWriteExits130AndLeavesNothing) {
  const fs::path dir = out_dir();
  const fs::path csv = dir / "out" / "passes.csv";
  const int code =
      interrupt_write("profile --width 32 --height 18 --frames 40 --warmup 0 --csv " + csv.string(),
                      csv, SIGINT, dir / "log");
  EXPECT_EQ(code, 130) << read_text(dir / "log");
  EXPECT_EQ(listing(dir / "out"), std::vector<std::string>{});
}

// The benchmark's report is written last, file by file: a signal during bench.md leaves the
// folder as it was (no report yet, no temporary).
TEST(Signals, SigtermDuringABenchReportWriteExits143AndLeavesNothing) {
  const fs::path dir = out_dir();
  const fs::path md = dir / "out" / "bench.md";
  const int code = interrupt_write(
      "bench --width 16 --height 16 --frames 1 --warmup 0 --rounds 1 "
      "--resolutions 16x16 --out-dir " +
          (dir / "out").string(),
      md, SIGTERM, dir / "log");
  EXPECT_EQ(code, 143) << read_text(dir / "log");
  EXPECT_EQ(listing(dir / "out"), std::vector<std::string>{});
}

// Before any file is written: the exit code is the same and the folder stays empty.
TEST(Signals, SigtermWhileRenderingExits143) {
  const fs::path dir = out_dir();
  Spawned nimbus = spawn_command(std::string(NIMBUS_BINARY) +
                                     " render --width 64 --height 36 --frames 100000 --out " +
                                     (dir / "out" / "frame.png").string(),
                                 (dir / "log").string());
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_FALSE(has_exited(nimbus)) << read_text(dir / "log");
  kill(nimbus.pid, SIGTERM);
  EXPECT_EQ(wait_for_exit(nimbus, std::chrono::seconds(60)), 143) << read_text(dir / "log");
  EXPECT_EQ(listing(dir / "out"), std::vector<std::string>{});
}

// The registry the handler reads: a slot per live temporary, freed when the write ends.
TEST(Signals, TemporariesAreRegisteredOnlyWhileWritten) {
  const fs::path dir = out_dir();
  EXPECT_EQ(nimbus::live_temporaries(), 0);
  int during = -1;
  nimbus::write_atomically(dir / "x.txt", [&](const fs::path& temp) {
    during = nimbus::live_temporaries();
    std::ofstream(temp) << "x";
  });
  EXPECT_EQ(during, 1);
  EXPECT_EQ(nimbus::live_temporaries(), 0);
  EXPECT_THROW(nimbus::write_atomically(dir / "y.txt",
                                        [](const fs::path&) { throw nimbus::IoError("disk"); }),
               nimbus::IoError);
  EXPECT_EQ(nimbus::live_temporaries(), 0) << "a failed write keeps its slot";
  std::vector<int> slots;
  for (int i = 0; i < nimbus::k_live_temporaries; ++i)
    slots.push_back(nimbus::register_temporary(dir / std::string("t").append(std::to_string(i))));
  EXPECT_EQ(nimbus::register_temporary(dir / "one too many"), -1);
  for (int s : slots) nimbus::unregister_temporary(s);
  EXPECT_EQ(nimbus::live_temporaries(), 0);
}

}  // namespace
