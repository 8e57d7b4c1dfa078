// The `nimbus` executable as a user runs it: real files out, bad input rejected with one line on
// stderr, exit code 2 and no file left behind. Renders run with validation (exit 3 on messages).
#include <ImfChannelList.h>
#include <ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "run_command.h"

namespace {
namespace fs = std::filesystem;

CommandResult nimbus(const std::string& args) {
  return run_nimbus(args);
}

// The running test's own folder (ctest runs each test as its own process, in parallel), so the
// scan for unexpected files sees no other test's output.
fs::path out_dir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(test->test_suite_name()) + "." + test->name();
  std::replace(name.begin(), name.end(), '/', '_');
  fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / "cli" / name;
  fs::create_directories(dir);
  return dir;
}

std::vector<uint8_t> load_png(const fs::path& path, int& w, int& h) {
  int n;
  unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!pixels) return {};
  std::vector<uint8_t> out(pixels, pixels + size_t(w) * h * 4);
  stbi_image_free(pixels);
  return out;
}

// A rendered picture, not a black, flat or garbage one: the default scene's sky is bright
// (mean RGB well above 40 of 255) and varies (a gradient, clouds: many distinct colours).
void expect_a_picture(const std::vector<uint8_t>& rgba, const std::string& what) {
  ASSERT_FALSE(rgba.empty()) << what;
  double sum = 0;
  std::set<uint32_t> colours;
  for (size_t p = 0; p < rgba.size(); p += 4) {
    sum += rgba[p] + rgba[p + 1] + rgba[p + 2];
    colours.insert(uint32_t(rgba[p]) << 16 | uint32_t(rgba[p + 1]) << 8 | rgba[p + 2]);
    EXPECT_EQ(rgba[p + 3], 255) << what << ": alpha at pixel " << p / 4;
  }
  const double mean = sum / (rgba.size() / 4 * 3);
  EXPECT_GT(mean, 40.0) << what << " is (nearly) black";
  EXPECT_GT(colours.size(), 20u) << what << " is (nearly) flat";
}

double psnr(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double squared = 0;
  size_t n = 0;
  for (size_t p = 0; p < a.size() && a.size() == b.size(); p += 4)
    for (int c = 0; c < 3; ++c, ++n) squared += double(a[p + c] - b[p + c]) * (a[p + c] - b[p + c]);
  if (n == 0) return 0;
  return squared == 0 ? 1e9 : 10.0 * std::log10(255.0 * 255.0 * n / squared);
}

fs::path fresh(const std::string& name) {
  fs::path p = out_dir() / name;
  fs::remove(p);
  return p;
}

bool only_expected_files(const std::vector<std::string>& allowed) {
  for (const auto& e : fs::directory_iterator(out_dir())) {
    std::string name = e.path().filename().string();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      ADD_FAILURE() << "unexpected file " << name;
      return false;
    }
  }
  return true;
}

size_t line_count(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

TEST(Cli, RenderWritesAn8BitSrgbPng) {
  fs::path png = fresh("frame.png");
  CommandResult r =
      nimbus("render --validation --width 64 --height 36 --frames 2 --out " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int w, h, n;
  ASSERT_TRUE(stbi_info(png.c_str(), &w, &h, &n));
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 36);
  EXPECT_EQ(n, 4);
  expect_a_picture(load_png(png, w, h), png.filename().string());
  std::ifstream in(png, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(bytes.find("sRGB"), std::string::npos);
  EXPECT_EQ(bytes[24], 8) << "bit depth";
}

TEST(Cli, RenderWritesAHalfFloatRgbaExr) {
  fs::path exr = fresh("frame.exr");
  CommandResult r =
      nimbus("render --validation --width 48 --height 30 --frames 2 --out " + exr.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Imf::RgbaInputFile file(exr.c_str());
  Imath::Box2i box = file.dataWindow();
  EXPECT_EQ(box.max.x - box.min.x + 1, 48);
  EXPECT_EQ(box.max.y - box.min.y + 1, 30);
  for (const char* c : {"R", "G", "B", "A"}) {
    ASSERT_NE(file.header().channels().findChannel(c), nullptr);
    EXPECT_EQ(file.header().channels().findChannel(c)->type, Imf::HALF);
  }
  std::vector<Imf::Rgba> px(48 * 30);
  file.setFrameBuffer(px.data(), 1, 48);
  file.readPixels(box.min.y, box.max.y);
  float sky_blue = px[5].b;  // top row: linear HDR sky, not tonemapped, not clamped
  EXPECT_GT(sky_blue, 0.2f);
  EXPECT_EQ(float(px[5].a), 1.0f);
}

struct BadInput {
  std::string name;
  std::string args;
  std::string message;  // expected part of the one-line error
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, OneLineErrorExitCode2AndNoFile) {
  fs::path bad_json = out_dir() / "bad.json";
  std::ofstream(bad_json) << "{\"sun\": {\"elevation_deg\": 500}}";
  fs::path broken_json = out_dir() / "broken.json";
  std::ofstream(broken_json) << "{\"sun\": ";
  fs::path weather_json = out_dir() / "weather.json";
  std::ofstream(weather_json) << "{\"weather\": {\"image\": \"no-such-map.png\"}}";
  fs::path png = fresh("never.png");
  std::string args = GetParam().args;
  for (auto [from, to] : {std::pair<std::string, std::string>{"BAD_JSON", bad_json.string()},
                          {"BROKEN_JSON", broken_json.string()},
                          {"WEATHER_JSON", weather_json.string()},
                          {"OUT", png.string()}})
    if (auto pos = args.find(from); pos != std::string::npos) args.replace(pos, from.size(), to);
  CommandResult r = nimbus(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(line_count(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(png));
  only_expected_files({"frame.png", "frame.exr", "bad.json", "broken.json", "weather.json"});
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadInput{"unknown_flag", "render --bogus --out OUT", "--bogus"},
        BadInput{"zero_width", "render --width 0 --out OUT", "--width"},
        BadInput{"absurd_height", "render --height 20000 --out OUT", "--height"},
        BadInput{"non_numeric_width", "render --width abc --out OUT", "--width"},
        BadInput{"zero_frames", "render --frames 0 --out OUT", "--frames"},
        BadInput{"missing_scene", "render --scene /nonexistent/scene.json --out OUT",
                 "/nonexistent/scene.json"},
        BadInput{"out_of_range_key", "render --scene BAD_JSON --out OUT",
                 "'sun.elevation_deg' = 500 is outside [-10, 90]"},
        BadInput{"broken_json", "render --scene BROKEN_JSON --out OUT", "invalid JSON"},
        BadInput{"missing_out_folder", "render --out /nonexistent-folder/x.png",
                 "output folder '/nonexistent-folder' does not exist"},
        BadInput{"unknown_extension", "render --out OUT.jpg", "unknown extension"},
        BadInput{"unknown_command", "frobnicate", "unknown command 'frobnicate'"},
        BadInput{"unknown_debug_view", "render --debug-view sparkles --out OUT", "--debug-view"},
        BadInput{"unknown_scene_name", "render --scene nosuchscene --out OUT",
                 "no shipped scene 'nosuchscene'"},
        BadInput{"missing_noise_folder", "render --noise /nonexistent-noise --out OUT",
                 "cannot open noise file '/nonexistent-noise/base.nvol'"},
        BadInput{"missing_weather_image", "render --scene WEATHER_JSON --out OUT",
                 "cannot open weather image"},
        BadInput{"bake_noise_missing_folder", "bake-noise --out /nonexistent-folder",
                 "output folder '/nonexistent-folder' does not exist"},
        BadInput{"set_unknown_key", "render --set clouds.nope=1 --out OUT",
                 "nimbus: --set: unknown key 'clouds.nope'"},
        BadInput{"set_out_of_range", "render --set clouds.coverage=3 --out OUT",
                 "nimbus: --set: key 'clouds.coverage' = 3 is outside [0, 2] (x)"},
        BadInput{"set_not_a_number", "render --set clouds.coverage=lots --out OUT",
                 "nimbus: --set: key 'clouds.coverage' must be a number, not string"},
        BadInput{"set_not_a_switch", "render --set temporal.enabled=yes --out OUT",
                 "nimbus: --set: key 'temporal.enabled' must be true or false, not string"},
        BadInput{"set_not_whole", "render --set march.max_steps=64.5 --out OUT",
                 "nimbus: --set: key 'march.max_steps' must be a whole number, not 64.5"},
        BadInput{"set_two_keys_disagree", "render --set clouds.bottom_km=5 --out OUT",
                 "nimbus: --set: clouds.top_km (4.5) must be at least 0.2 above clouds.bottom_km"},
        BadInput{"set_without_value", "render --set clouds.coverage --out OUT",
                 "nimbus: --set: 'clouds.coverage' is not KEY=VALUE"},
        BadInput{"set_after_file", "render --scene BAD_JSON --set sun.elevation_deg=5 --out OUT",
                 "'sun.elevation_deg' = 500 is outside [-10, 90]"},
        BadInput{"profile_set", "profile --set path.frame_s=0 --csv OUT.csv",
                 "nimbus: --set: key 'path.frame_s' = 0 is outside [0.001, 60] (s)"},
        BadInput{"sky_model", "render --set sky.model=cloudy --out OUT",
                 "nimbus: --set: key 'sky.model' = 'cloudy' is not one of atmosphere / preetham"},
        BadInput{"demo_set", "demo --set sun.elevaton_deg=5",
                 "nimbus: --set: unknown key 'sun.elevaton_deg'"},
        BadInput{"bench_set", "bench --set god_rays.strength=9 --out-dir /tmp",
                 "nimbus: --set: key 'god_rays.strength' = 9 is outside [0, 4] (x)"},
        BadInput{"bench_set_matrix_switch", "bench --set optimise.cheap_sampling=false",
                 "nimbus: --set: key 'optimise.cheap_sampling' is set by every benchmark"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(Cli, PercentPatternWritesEveryFrameOfASequence) {
  fs::path dir = out_dir() / "sequence";
  fs::remove_all(dir);
  fs::create_directories(dir);
  CommandResult r = nimbus("render --validation --width 32 --height 18 --frames 3 --out " +
                           (dir / "frame_%02d.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::vector<uint8_t>> frames;
  for (const char* name : {"frame_00.png", "frame_01.png", "frame_02.png"}) {
    int w = 0, h = 0;
    frames.push_back(load_png(dir / name, w, h));
    EXPECT_EQ(w, 32) << name;
    EXPECT_EQ(h, 18) << name;
    expect_a_picture(frames.back(), name);
  }
  EXPECT_FALSE(fs::exists(dir / "frame_03.png"));
  // Each file is its own frame of one static view: the temporal pipeline traces other pixels
  // and jitters the ray starts every frame, so no two files are the same image, but all show
  // the same scene (measured here: 27.7 and 31.2 dB between consecutive frames at this size).
  for (size_t i = 0; i + 1 < frames.size(); ++i) {
    EXPECT_NE(frames[i], frames[i + 1]) << "frames " << i << " and " << i + 1 << " are one image";
    const double db = psnr(frames[i], frames[i + 1]);
    std::printf("frames %zu and %zu: %.1f dB\n", i, i + 1, db);
    EXPECT_GT(db, 20.0) << "frames " << i << " and " << i + 1;
  }
  CommandResult bad = nimbus("render --out " + (dir / "frame_%s.png").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("may hold one %d"), std::string::npos) << bad.output;
}

// The running test's own folder, like every test's here.
fs::path set_dir() {
  return out_dir();
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// `--set` is the key in the scene file: the same picture, byte for byte.
TEST(Cli, SetRendersExactlyWhatTheSceneFileRenders) {
  // The default scene (cumulus) with clouds.coverage = 0.3, as a file.
  std::string cumulus = file_bytes(fs::path(NIMBUS_SOURCE_DIR) / "scenes/cumulus.json");
  const size_t end = cumulus.rfind('}');
  ASSERT_NE(end, std::string::npos);
  fs::path scene = set_dir() / "coverage.json";
  std::ofstream(scene) << cumulus.substr(0, end) << R"(, "clouds": {"coverage": 0.3}})";
  fs::path from_file = set_dir() / "file.exr", from_set = set_dir() / "set.exr",
           plain = set_dir() / "plain.exr";
  const std::string common = "render --validation --width 48 --height 27 --frames 3 ";
  CommandResult a = nimbus(common + "--scene " + scene.string() + " --out " + from_file.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  CommandResult b = nimbus(common + "--set clouds.coverage=0.3 --out " + from_set.string());
  ASSERT_EQ(b.exit_code, 0) << b.output;
  CommandResult c = nimbus(common + "--out " + plain.string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const std::string set_bytes = file_bytes(from_set);
  EXPECT_FALSE(set_bytes.empty());
  EXPECT_TRUE(set_bytes == file_bytes(from_file)) << "--set and the scene file differ";
  EXPECT_FALSE(set_bytes == file_bytes(plain)) << "--set clouds.coverage changed nothing";
  for (const fs::path& p : {scene, from_file, from_set, plain}) fs::remove(p);
}

// The file error and the --set error are one message, from a different origin.
TEST(Cli, SetErrorIsTheSceneFileError) {
  fs::path scene = set_dir() / "steep.json", png = set_dir() / "never.png";
  std::ofstream(scene) << R"({"camera": {"pitch_deg": 95}})";
  CommandResult file = nimbus("render --scene " + scene.string() + " --out " + png.string());
  CommandResult set = nimbus("render --set camera.pitch_deg=95 --out " + png.string());
  EXPECT_FALSE(fs::exists(png));
  fs::remove(scene);
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_EQ(file.output, "nimbus: " + scene.string() +
                             ": key 'camera.pitch_deg' = 95 is outside [-89, 89] (degrees)\n");
  EXPECT_EQ(set.output,
            "nimbus: --set: key 'camera.pitch_deg' = 95 is outside [-89, 89] "
            "(degrees)\n");
}

TEST(Cli, UnknownCommandListsEveryCommand) {
  CommandResult r = nimbus("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "nimbus: unknown command 'frobnicate'; commands: render, profile, bench, demo, "
            "bake-noise, compare, reference, devices, scene-keys\n");
}

TEST(Cli, HelpExitsZero) {
  CommandResult r = nimbus("render --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("--frames"), std::string::npos) << r.output;
}

}  // namespace
