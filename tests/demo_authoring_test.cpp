// The demo as an authoring tool, driven by an input script (--input: GLFW-like events through
// the same InputDevice as the window's) under Xvfb, validation on: F1 hides the panel and the
// picture changes only where the panel was; H shows the key help; a preset chosen or a scene
// file dropped onto the window changes the picture to that scene's; flying with W and C prints
// the moved camera as scene JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "demo_support.h"
#include "image_compare.h"

namespace {
using namespace demo_support;

class DemoAuthoring : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null") != 0)
      GTEST_SKIP() << "xvfb-run is not installed (cmake/install-deps.sh installs it)";
  }

  // Writes `script` to a file of this test's and returns "--input FILE".
  std::string input(const std::string& name, const std::string& script) {
    const fs::path p = dir("demo-authoring") / (name + ".txt");
    std::ofstream(p) << script;
    return "--input " + p.string();
  }

  // Runs the demo for `frames` frames at 320x180 with `args` and returns its last frame.
  std::vector<uint8_t> shot(const std::string& name, const std::string& args,
                            std::string* output = nullptr, int frames = 4) {
    const fs::path png = dir("demo-authoring") / (name + ".png");
    fs::remove(png);
    std::string out;
    EXPECT_EQ(run(demo("--width 320 --height 180 --frames " + std::to_string(frames) + " " + args +
                       " --screenshot " + png.string()),
                  &out),
              0)
        << out;
    if (output) *output = out;
    int w = 0, h = 0;
    std::vector<uint8_t> rgba = load(png, w, h);
    EXPECT_EQ(w, 320) << name;
    EXPECT_EQ(h, 180) << name;
    return rgba;
  }
};

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
  bool contains(int px, int py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

TEST_F(DemoAuthoring, F1HidesThePanelAndOnlyThePanelsPixelsChange) {
  std::string printed;
  const auto with_panel = shot("panel", input("panel", "1 print panel\n"), &printed);
  Rect panel;
  const size_t at = printed.find("panel: ");
  ASSERT_NE(at, std::string::npos) << printed;
  ASSERT_EQ(std::sscanf(printed.c_str() + at, "panel: %d %d %d %d", &panel.x, &panel.y, &panel.w,
                        &panel.h),
            4)
      << printed;
  EXPECT_GT(panel.w, 100);
  // 330 pixels wide at content scale 1 (a quarter of a 1280-wide window), but in a small window
  // no more than 45% of its width or 200 pixels, whichever is more.
  EXPECT_LE(panel.w, 200) << "the panel should leave most of a small window to the picture";
  const auto hidden = shot("hidden", input("hidden", "1 key F1 tap\n3 print panel\n"), &printed);
  EXPECT_NE(printed.find("panel: hidden"), std::string::npos) << printed;
  const auto no_ui = shot("no-ui", "--no-ui");
  ASSERT_EQ(with_panel.size(), hidden.size());
  ASSERT_EQ(hidden.size(), no_ui.size());
  // Hidden, the panel leaves the frame exactly as the demo without a UI draws it.
  EXPECT_EQ(hidden, no_ui) << "F1 should hide everything the UI drew";
  size_t inside = 0, changed_inside = 0, changed_outside = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) {
      const size_t p = (size_t(y) * 320 + size_t(x)) * 4;
      const bool differs = !std::equal(&with_panel[p], &with_panel[p] + 4, &hidden[p]);
      if (panel.contains(x, y)) {
        ++inside;
        changed_inside += differs;
      } else {
        changed_outside += differs;
      }
    }
  std::printf("panel %dx%d at %d,%d: %zu of %zu pixels inside it changed, %zu outside\n", panel.w,
              panel.h, panel.x, panel.y, changed_inside, inside, changed_outside);
  EXPECT_EQ(changed_outside, 0u);
  EXPECT_GT(double(changed_inside), 0.5 * double(inside));
  // H over the hidden panel: the help overlay, in the middle of the window.
  const auto help = shot("help", input("help", "1 key F1 tap\n1 key H tap\n"));
  auto diff = nimbus::testing::compare_rgba8(help, no_ui);
  EXPECT_GT(diff.changed_fraction, 0.1) << "H should show the key help";
  const size_t centre = (size_t(90) * 320 + 160) * 4;
  EXPECT_FALSE(std::equal(&help[centre], &help[centre] + 4, &no_ui[centre]));
}

TEST_F(DemoAuthoring, APresetOrADroppedSceneFileChangesThePicture) {
  const auto cumulus = shot("cumulus", "--no-ui");
  const auto preset = shot("preset", "--no-ui " + input("preset", "0 preset rain\n"));
  const auto dropped =
      shot("dropped", "--no-ui " + input("dropped", "0 drop " + std::string(NIMBUS_SOURCE_DIR) +
                                                        "/scenes/rain.json\n"));
  const auto rain = shot("rain", "--no-ui --scene rain");
  auto changed = nimbus::testing::compare_rgba8(preset, cumulus);
  std::printf("preset rain against cumulus: %.1f%% of the pixels changed\n",
              100 * changed.changed_fraction);
  EXPECT_GT(changed.changed_fraction, 0.3);
  EXPECT_EQ(preset, rain) << "the preset should render what --scene rain renders";
  EXPECT_EQ(dropped, rain) << "the dropped file should render what --scene rain renders";
}

TEST_F(DemoAuthoring, FlyingForwardThenCPrintsTheMovedCamera) {
  std::string out;
  // W held over frames 1 to 3 (yaw 0: north), then C prints the camera.
  shot("fly", "--no-ui " + input("fly", "1 key W down\n4 key W up\n5 key C tap\n"), &out, 7);
  const size_t start = out.find("{\n  \"camera\"");
  ASSERT_NE(start, std::string::npos) << out;
  const size_t end = out.find("\n}", start);
  ASSERT_NE(end, std::string::npos) << out;
  auto camera = nlohmann::json::parse(out.substr(start, end + 2 - start))["camera"];
  EXPECT_GT(camera["north_km"].get<double>(), 0.0) << camera.dump();
  EXPECT_EQ(camera["east_km"].get<double>(), 0.0) << camera.dump();
  EXPECT_EQ(camera["altitude_m"].get<double>(), 50.0) << camera.dump();
}

// The painter (M) over the hidden panel; `stroke` adds the brush and a left drag across the
// middle of the map view printed by the first run.
TEST_F(DemoAuthoring, AStrokeChangesTheWeatherTexelsUnderItTheCloudsAndTheSavedPng) {
  const fs::path d = dir("demo-authoring");
  const fs::path before = d / "weather-before.png", after = d / "weather-after.png",
                 saved = d / "painted-scene.json";
  for (const fs::path& p : {before, after, saved}) fs::remove(p);
  const std::string open = "0 key F1 tap\n1 key M tap\n4 print painter\n";
  std::string printed;
  const auto unpainted =
      shot("unpainted", input("unpainted", open + "4 save-weather " + before.string() + "\n"),
           &printed, 12);
  int wx, wy, ww, wh, mx, my, side;
  const size_t at = printed.find("painter: ");
  ASSERT_NE(at, std::string::npos) << printed;
  ASSERT_EQ(std::sscanf(printed.c_str() + at, "painter: window %d %d %d %d map %d %d %d", &wx, &wy,
                        &ww, &wh, &mx, &my, &side),
            7)
      << printed;
  // Fill coverage (channel 0 toward 1) with a hard brush of 256 texels, dragged from the map's
  // centre a tenth of the way east.
  const int cx = mx + side / 2, cy = my + side / 2;
  const std::string stroke = "4 brush 0 256 1 0 1\n5 move " + std::to_string(cx) + " " +
                             std::to_string(cy) + "\n6 button left down\n7 move " +
                             std::to_string(cx + side / 10) + " " + std::to_string(cy) +
                             "\n8 button left up\n9 save-weather " + after.string() +
                             "\n10 save-scene " + saved.string() + "\n";
  const auto painted = shot("painted", input("painted", open + stroke), &printed, 12);

  int w, h, w2, h2;
  const auto map_before = load(before, w, h);
  const auto map_after = load(after, w2, h2);
  ASSERT_EQ(w, 512) << "the generated weather map should have been read back";
  ASSERT_EQ(w2, 512);
  ASSERT_EQ(h2, h);
  auto texel = [&](const std::vector<uint8_t>& m, int x, int y, int c) {
    return m[(size_t(y) * size_t(w) + size_t(x)) * 4 + size_t(c)];
  };
  const double end_u = double(side / 2 + side / 10) / double(side);  // the drag's end
  size_t filled = 0, under = 0, outside_changed = 0, other_channels_changed = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // The stroke's dabs lie on the row through the middle, from u = 0.5 to end_u; the map
      // tiles, so the brush wraps round its edges.
      double dist = 1e9;
      for (int tile = -1; tile <= 1; ++tile) {
        const double tx = x + 0.5 + tile * w;
        const double dx = std::max(0.0, std::max(w * 0.5 - tx, tx - w * end_u));
        dist = std::min(dist, std::hypot(dx, y + 0.5 - h * 0.5));
      }
      if (dist < 250) {
        ++under;
        filled += texel(map_after, x, y, 0) == 255;
      } else if (dist > 262) {
        outside_changed += texel(map_after, x, y, 0) != texel(map_before, x, y, 0);
      }
      for (int c = 1; c < 4; ++c)
        other_channels_changed += texel(map_after, x, y, c) != texel(map_before, x, y, c);
    }
  std::printf("stroke: %zu of %zu texels under it filled, %zu changed away from it\n", filled,
              under, outside_changed);
  EXPECT_EQ(filled, under) << "every texel under the hard brush should be full coverage";
  EXPECT_EQ(outside_changed, 0u);
  EXPECT_EQ(other_channels_changed, 0u);
  size_t before_full = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) before_full += texel(map_before, x, y, 0) == 255;
  EXPECT_LT(before_full, under / 2) << "the generated map should not have been full already";

  // The clouds follow: the picture left of the painter's window changes.
  size_t region = 0, changed = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < std::min(wx, 320); ++x) {
      const size_t p = (size_t(y) * 320 + size_t(x)) * 4;
      ++region;
      changed += !std::equal(&painted[p], &painted[p] + 4, &unpainted[p]);
    }
  std::printf("clouds: %zu of %zu pixels left of the painter changed\n", changed, region);
  EXPECT_GT(double(changed), 0.05 * double(region));

  // The saved scene refers to the saved map, relative to the scene's folder.
  std::ifstream scene_file(saved);
  ASSERT_TRUE(scene_file) << printed;
  auto scene = nlohmann::json::parse(scene_file);
  EXPECT_EQ(scene["weather"]["image"], "weather-after.png") << scene.dump();
}

TEST_F(DemoAuthoring, BadInputScriptIsAnInputError) {
  const std::string args = input("bad", "1 key W down\n2 jump\n");
  std::string out;
  EXPECT_EQ(run(demo("--frames 1 " + args), &out), 2) << out;
  EXPECT_NE(out.find("bad.txt:2: unknown event 'jump'"), std::string::npos) << out;
}

}  // namespace
