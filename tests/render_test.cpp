// The cloud model on the GPU (lavapipe in CI, validation on): golden images of every shipped
// scene, determinism, what each optimisation saves and that it keeps the picture, the baked
// noise (tiling, files) and weather-map images.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gpu_test_support.h"
#include "image_compare.h"
#include "io/image_writer.h"
#include "io/texture_files.h"
#include "passes/noise_bake_pass.h"
#include "renderer/renderer.h"
#include "vk/env_switch.h"

namespace nimbus {
namespace {
namespace fs = std::filesystem;
using testing::compare_rgba8;
using testing::validated_context;
using testing::ValidationGuard;

// One renderer for the whole binary: the noise is baked once.
Renderer& renderer() {
  static Renderer r(validated_context());
  return r;
}

RenderResult render(const Scene& scene, uint32_t w, uint32_t h, uint32_t frames = 1) {
  return renderer().render({.frame = {.scene = scene, .width = w, .height = h}, .frames = frames});
}

fs::path output_dir(const std::string& sub) {
  fs::path dir = fs::path(NIMBUS_TEST_OUTPUT_DIR) / sub;
  fs::create_directories(dir);
  return dir;
}

std::vector<uint8_t> read_png(const fs::path& path, int expected_w, int expected_h) {
  int w, h, n;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) return {};
  std::vector<uint8_t> out;
  if (w == expected_w && h == expected_h) out.assign(data, data + size_t(w) * h * 4);
  stbi_image_free(data);
  return out;
}

// ---- golden images ----------------------------------------------------------------------------

constexpr uint32_t kGoldenW = 192, kGoldenH = 108;
// Goldens tolerate rounding noise (a few LSB on a few pixels) and fail on a real change.
constexpr double kMinPsnr = 40.0, kMaxChanged = 0.002;

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesCommittedImage) {
  ValidationGuard guard;
  const std::string name = GetParam();
  // Four frames: with the temporal pipeline every pixel has been traced once.
  RenderResult result = render(embedded_scene(name), kGoldenW, kGoldenH, 4);
  fs::path golden = fs::path(NIMBUS_SOURCE_DIR) / "tests" / "golden" / (name + ".png");
  if (nimbus::env_switch("NIMBUS_UPDATE_GOLDENS")) {  // =0 or =false: compare, do not write
    write_png(golden, kGoldenW, kGoldenH, result.ldr);
    GTEST_SKIP() << "regenerated " << golden;
  }
  std::vector<uint8_t> expected = read_png(golden, kGoldenW, kGoldenH);
  ASSERT_FALSE(expected.empty()) << "missing or wrong-sized golden " << golden
                                 << " (regenerate: NIMBUS_UPDATE_GOLDENS=1 ctest -R Golden)";
  auto diff = compare_rgba8(result.ldr, expected);
  std::printf("%s: PSNR %.1f dB, %.3f%% of pixels changed\n", name.c_str(), diff.psnr_db,
              100.0 * diff.changed_fraction);
  if (diff.psnr_db < kMinPsnr || diff.changed_fraction > kMaxChanged) {
    fs::path dir = output_dir("golden");
    write_png(dir / (name + ".actual.png"), kGoldenW, kGoldenH, result.ldr);
    write_png(dir / (name + ".diff.png"), kGoldenW, kGoldenH, diff.diff);
    ADD_FAILURE() << name << " differs from its golden: PSNR " << diff.psnr_db << " dB (min "
                  << kMinPsnr << "), " << 100.0 * diff.changed_fraction << "% changed (max "
                  << 100.0 * kMaxChanged << "%). Actual: " << (dir / (name + ".actual.png"))
                  << ", difference x8: " << (dir / (name + ".diff.png"));
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, Golden, ::testing::ValuesIn(embedded_scene_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(Render, TwoRunsAreBitIdentical) {
  ValidationGuard guard;
  Scene scene = default_scene();
  RenderResult a = render(scene, 96, 54, 2);
  RenderResult b = render(scene, 96, 54, 2);
  EXPECT_EQ(a.ldr, b.ldr);
  EXPECT_EQ(a.counters.steps, b.counters.steps);
  EXPECT_GT(a.counters.rays, 0u);
}

// The cloud trace, the reprojection and the sky draw the rows beyond the horizon with cheaper
// pipelines (passes/frame_rows.h): the same picture to the bit and the same work counted, for
// views where the split falls inside the frame (the default, a camera looking down from under
// the layer, the temporal block 4, no temporal pipeline, a pan that moves the horizon) and one
// where nothing is split (above the layer).
TEST(Render, SplittingAtTheHorizonChangesNoPixel) {
  ValidationGuard guard;
  struct View {
    const char* name;
    Scene scene;
    uint32_t frames;
  };
  std::vector<View> views;
  views.push_back({"default", default_scene(), 6});
  Scene down = embedded_scene("rain");
  down.camera.pitch_deg = -12.0f;
  views.push_back({"rain, looking down", down, 4});
  Scene block4 = default_scene();
  block4.temporal.block = 4;
  views.push_back({"block 4", block4, 5});
  Scene still = default_scene();
  still.temporal.enabled = false;
  views.push_back({"no temporal", still, 2});
  Scene pan = default_scene();
  pan.path.pitch_dps = -40.0f;
  pan.path.yaw_dps = 30.0f;
  views.push_back({"pan", pan, 4});
  Scene above = default_scene();
  above.camera.altitude_m = above.clouds.top_km * 1000.0f + 1000.0f;
  above.camera.pitch_deg = -30.0f;
  views.push_back({"above the layer", above, 2});
  for (const View& v : views) {
    FrameSettings split{.scene = v.scene, .width = 128, .height = 72};
    FrameSettings whole = split;
    whole.split_at_horizon = false;
    RenderResult a = renderer().render({.frame = split, .frames = v.frames});
    RenderResult b = renderer().render({.frame = whole, .frames = v.frames});
    EXPECT_EQ(a.ldr, b.ldr) << v.name;
    EXPECT_EQ(a.counters.rays, b.counters.rays) << v.name;
    EXPECT_EQ(a.counters.passes, b.counters.passes) << v.name;
    EXPECT_NE(a.plan.find("cloud trace clear"), std::string::npos) << v.name;
    EXPECT_EQ(b.plan.find("cloud trace clear"), std::string::npos) << v.name;
  }
}

// `nimbus bench` prices the cloud passes' fetches by taking each twice (FrameSettings.fetch_twice,
// cloud_fetch in shared/cloud_density.glsl): the second fetch must change no pixel and no count,
// with and without the light volume (whose pass takes the cones' fetches twice too), or the
// bench would time another picture.
TEST(Render, TakingEveryFetchTwiceChangesNoPixel) {
  ValidationGuard guard;
  Scene volume = embedded_scene("bench-40");
  volume.optimise.light_volume = true;
  for (const Scene& scene : {default_scene(), volume}) {
    SCOPED_TRACE(scene.optimise.light_volume ? "light volume" : "default");
    FrameSettings once{.scene = scene, .width = 96, .height = 54};
    FrameSettings twice = once;
    twice.fetch_twice = true;
    RenderResult a = renderer().render({.frame = once, .frames = 3});
    RenderResult b = renderer().render({.frame = twice, .frames = 3});
    EXPECT_EQ(a.ldr, b.ldr);
    EXPECT_EQ(a.counters.rays, b.counters.rays);
    EXPECT_EQ(a.counters.steps, b.counters.steps);
    EXPECT_EQ(a.counters.density_samples, b.counters.density_samples);
    EXPECT_EQ(a.counters.cheap_samples, b.counters.cheap_samples);
    EXPECT_EQ(a.counters.light_samples, b.counters.light_samples);
    EXPECT_EQ(a.counters.volume_samples, b.counters.volume_samples);
    EXPECT_EQ(a.counters.passes, b.counters.passes);
    EXPECT_EQ(a.counters.subgroup_passes, b.counters.subgroup_passes);
    EXPECT_GT(a.counters.density_samples, 0u);
    EXPECT_EQ(a.counters.volume_samples > 0, scene.optimise.light_volume);
  }
}

// ---- optimisation switches ------------------------------------------------------------------

Scene all_optimisations_off(Scene s) {
  s.optimise = {false, false, false, false, false, false};
  return s;
}

struct Switch {
  const char* name;
  bool Scene::Optimise::*flag;
  uint32_t gpu::CloudCounters::*cost;  // the work the switch must reduce
};

class Optimisation : public ::testing::TestWithParam<Switch> {};

TEST_P(Optimisation, CostsLessAndKeepsThePicture) {
  ValidationGuard guard;
  const Switch sw = GetParam();
  Scene off = all_optimisations_off(embedded_scene("bench-40"));
  Scene on = off;
  on.optimise.*sw.flag = true;
  RenderResult base = render(off, 128, 72);
  RenderResult fast = render(on, 128, 72);
  auto diff = compare_rgba8(fast.ldr, base.ldr);
  std::printf("%s: cost %u -> %u (%.2fx less), PSNR %.1f dB against all-off\n", sw.name,
              base.counters.*sw.cost, fast.counters.*sw.cost,
              double(base.counters.*sw.cost) / std::max(1u, fast.counters.*sw.cost), diff.psnr_db);
  EXPECT_LT(fast.counters.*sw.cost, base.counters.*sw.cost * 0.9);
  EXPECT_GE(diff.psnr_db, 30.0);
}

INSTANTIATE_TEST_SUITE_P(
    EachSwitch, Optimisation,
    ::testing::Values(
        Switch{"early_termination", &Scene::Optimise::early_termination,
               &gpu::CloudCounters::steps},
        Switch{"adaptive_steps", &Scene::Optimise::adaptive_steps, &gpu::CloudCounters::steps},
        Switch{"empty_space_skipping", &Scene::Optimise::empty_space_skipping,
               &gpu::CloudCounters::density_samples},
        Switch{"cheap_sampling", &Scene::Optimise::cheap_sampling,
               &gpu::CloudCounters::density_samples},
        Switch{"cheap_lighting", &Scene::Optimise::cheap_lighting,
               &gpu::CloudCounters::light_samples},
        Switch{"light_volume", &Scene::Optimise::light_volume, &gpu::CloudCounters::light_samples}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Render, AllOptimisationsTogetherKeepThePicture) {
  ValidationGuard guard;
  Scene on = embedded_scene("bench-40");
  RenderResult fast = render(on, 128, 72);
  RenderResult slow = render(all_optimisations_off(on), 128, 72);
  auto diff = compare_rgba8(fast.ldr, slow.ldr);
  std::printf("all: PSNR %.1f dB, density samples %u -> %u, light samples %u -> %u\n", diff.psnr_db,
              slow.counters.density_samples, fast.counters.density_samples,
              slow.counters.light_samples, fast.counters.light_samples);
  EXPECT_GE(diff.psnr_db, 28.0);
}

// ---- noise volumes --------------------------------------------------------------------------

struct Volume {
  ImageDesc desc;
  std::vector<uint8_t> texels;  // level 0 first
  int at(uint32_t x, uint32_t y, uint32_t z, int c) const {
    return texels[((size_t(z) * desc.height + y) * desc.width + x) * 4 + c];
  }
};

fs::path saved_noise() {
  static fs::path dir = [] {
    // This test's own folder: ctest runs the noise tests as parallel processes, each saving.
    fs::path d = output_dir(std::string("noise/") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    renderer().save_noise(d);
    return d;
  }();
  return dir;
}

Volume load_volume(const char* file, const ImageDesc& desc) {
  return {desc, load_noise_file(saved_noise() / file, desc)};
}

// A tiling volume continues across its faces: the step from the last slice to the first is as
// small as the step between neighbouring slices inside. (Untiled noise jumps there.)
void expect_tiles(const Volume& v, int channels, const char* what) {
  const uint32_t n = v.desc.width;
  for (int axis = 0; axis < (v.desc.is_3d() ? 3 : 2); ++axis)
    for (int c = 0; c < channels; ++c) {
      double across = 0, inside = 0;
      uint32_t count = 0;
      for (uint32_t a = 0; a < n; a += 3)
        for (uint32_t b = 0; b < (v.desc.is_3d() ? n : 1); b += 3) {
          auto texel = [&](uint32_t i) {
            if (axis == 0) return v.at(i, a, v.desc.is_3d() ? b : 0, c);
            if (axis == 1) return v.at(a, i, v.desc.is_3d() ? b : 0, c);
            return v.at(a, b, i, c);
          };
          across += std::abs(texel(n - 1) - texel(0));
          inside += std::abs(texel(n / 2) - texel(n / 2 + 1));
          ++count;
        }
      across /= count;
      inside /= count;
      EXPECT_GT(inside, 0.2) << what << " channel " << c << " is flat";
      EXPECT_LT(across, inside * 1.6 + 0.5) << what << " axis " << axis << " channel " << c
                                            << ": seam " << across << " vs interior " << inside;
    }
}

TEST(Noise, BakedVolumesTileSeamlessly) {
  ValidationGuard guard;
  expect_tiles(load_volume("base.nvol", base_noise_desc()), 4, "base");
  expect_tiles(load_volume("detail.nvol", detail_noise_desc()), 3, "detail");
  expect_tiles(load_volume("noise2d.nvol", noise_2d_desc()), 3, "noise 2d");
}

// Every texel of every mip level is the mean of its 2x2x2 block one level below (within the
// rounding of two 8-bit levels), for both 3D volumes: a downsample that skips texels, reads the
// wrong level or writes the wrong place fails somewhere.
void expect_mips_are_means(const Volume& v, const char* what) {
  size_t offset = 0;
  uint32_t n = v.desc.width;
  int checked = 0;
  for (uint32_t level = 1; level < v.desc.mip_levels; ++level) {
    const size_t below = offset;
    offset += size_t(n) * n * n * 4;
    const uint32_t half = n / 2;
    auto texel = [&](size_t base, uint32_t size, uint32_t x, uint32_t y, uint32_t z, int c) {
      return int(v.texels[base + ((size_t(z) * size + y) * size + x) * 4 + c]);
    };
    double worst = 0;
    for (uint32_t z = 0; z < half; ++z)
      for (uint32_t y = 0; y < half; ++y)
        for (uint32_t x = 0; x < half; ++x)
          for (int c = 0; c < 4; ++c) {
            int sum = 0;
            for (int i = 0; i < 8; ++i)
              sum += texel(below, n, 2 * x + (i & 1), 2 * y + ((i >> 1) & 1), 2 * z + (i >> 2), c);
            worst = std::max(worst, std::abs(texel(offset, half, x, y, z, c) - sum / 8.0));
            ++checked;
          }
    EXPECT_LE(worst, 1.0) << what << " level " << level;
    n = half;
  }
  EXPECT_GT(checked, 0) << what;
  EXPECT_EQ(offset + size_t(n) * n * n * 4, v.texels.size()) << what << ": every level checked";
}

TEST(Noise, MipLevelsAreAveragesOfTheLevelBelow) {
  expect_mips_are_means(load_volume("base.nvol", base_noise_desc()), "base");
  expect_mips_are_means(load_volume("detail.nvol", detail_noise_desc()), "detail");
}

TEST(Noise, LoadedVolumesRenderTheSameAsBakedOnes) {
  ValidationGuard guard;
  Scene scene = default_scene();
  RenderResult baked = render(scene, 64, 36);
  Renderer loaded_renderer(validated_context());
  loaded_renderer.load_noise(saved_noise());
  RenderResult loaded =
      loaded_renderer.render({.frame = {.scene = scene, .width = 64, .height = 36}});
  EXPECT_EQ(baked.ldr, loaded.ldr);
}

std::string load_error(const fs::path& path, const ImageDesc& desc) {
  try {
    load_noise_file(path, desc);
  } catch (const IoError& e) {
    return e.what();
  }
  return "loaded";
}

TEST(Noise, BadNoiseFilesAreClearErrors) {
  fs::path dir = output_dir("bad-noise");
  std::ifstream in(saved_noise() / "detail.nvol", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "truncated.nvol", std::ios::binary).write(bytes.data(), bytes.size() - 100);
  std::ofstream(dir / "garbage.nvol") << "not a volume";
  EXPECT_NE(load_error(dir / "missing.nvol", detail_noise_desc()).find("cannot open noise file"),
            std::string::npos);
  EXPECT_NE(
      load_error(dir / "garbage.nvol", detail_noise_desc()).find("is not a Nimbus noise file"),
      std::string::npos);
  EXPECT_NE(load_error(dir / "truncated.nvol", detail_noise_desc()).find("is truncated"),
            std::string::npos);
  std::string wrong = load_error(saved_noise() / "detail.nvol", base_noise_desc());
  EXPECT_NE(wrong.find("holds a 32x32x32 rgba8 volume with 6 mip levels; expected 128x128x128"),
            std::string::npos)
      << wrong;
}

// ---- persistent textures ----------------------------------------------------------------------

RenderResult weather_view(Renderer& r, const Scene& scene) {
  return r.render(
      {.frame = {.scene = scene, .width = 64, .height = 36, .debug_view = NIMBUS_VIEW_WEATHER}});
}

// The demo's case: the weather key changes between one graph's frames and the next's, on one
// renderer (one store). The weather pass re-runs and gives exactly what a fresh renderer gives
// for the new key; the noise, whose key did not change, is not baked again.
TEST(PersistentTextures, WeatherEditRemakesTheWeatherMapButNotTheNoise) {
  ValidationGuard guard;
  Renderer& r = renderer();
  Scene before = default_scene();
  Scene after = before;
  after.weather.seed += 5;
  after.weather.coverage_bias += 0.1f;
  RenderResult first = weather_view(r, before);
  const uint32_t bakes = r.store().productions("base noise");
  const uint32_t weathers = r.store().productions("weather map");
  ASSERT_GE(bakes, 1u);

  RenderResult edited = weather_view(r, after);
  EXPECT_EQ(r.store().productions("weather map"), weathers + 1);
  EXPECT_EQ(r.store().productions("base noise"), bakes);
  EXPECT_EQ(r.store().productions("detail noise"), bakes);
  EXPECT_EQ(r.store().productions("noise 2d"), bakes);
  EXPECT_NE(edited.ldr, first.ldr);
  // The plan of that render's first frame makes the weather map and bakes nothing.
  EXPECT_NE(edited.plan.find("frame 0:\n"), std::string::npos) << edited.plan;
  const std::string frame0 = edited.plan.substr(0, edited.plan.find("frame 1+:"));
  EXPECT_NE(frame0.find("pass 'weather map'"), std::string::npos) << edited.plan;
  EXPECT_EQ(frame0.find("pass 'bake base noise'"), std::string::npos) << edited.plan;

  Renderer fresh(validated_context());
  EXPECT_EQ(edited.ldr, weather_view(fresh, after).ldr);

  // Same key again: nothing is remade, and the picture is the same.
  EXPECT_EQ(weather_view(r, after).ldr, edited.ldr);
  EXPECT_EQ(r.store().productions("weather map"), weathers + 1);
  // Back to the first key: made again, exactly as the first time.
  EXPECT_EQ(weather_view(r, before).ldr, first.ldr);
  EXPECT_EQ(r.store().productions("weather map"), weathers + 2);
  EXPECT_EQ(r.store().productions("base noise"), bakes);
}

// ---- weather maps from images ---------------------------------------------------------------

TEST(Weather, ImageNamedBySceneDrivesCoverage) {
  ValidationGuard guard;
  fs::path dir = output_dir("weather");
  std::vector<uint8_t> empty(64 * 64 * 4, 0), full(64 * 64 * 4, 255);
  write_png(dir / "empty.png", 64, 64, empty);
  write_png(dir / "full.png", 64, 64, full);
  Scene scene = embedded_scene("bench-40");
  scene.folder = dir;
  scene.weather.image = "empty.png";
  RenderResult clear = render(scene, 64, 36);
  scene.weather.image = "full.png";
  RenderResult overcast = render(scene, 64, 36);
  EXPECT_EQ(clear.counters.density_samples, 0u);
  EXPECT_GT(overcast.counters.density_samples, 1000u);
  scene.weather.image = "missing.png";
  EXPECT_THROW(render(scene, 64, 36), IoError);
}

}  // namespace
}  // namespace nimbus
