// The demo's scene panels, drawn by Dear ImGui without a window or GPU: every key of the table,
// path.* included, gets a widget, under the header of its group.
#include <gtest/gtest.h>
#include <imgui.h>

#include <string>
#include <vector>

#include "io/scene.h"
#include "ui/scene_panel.h"

namespace nimbus {
namespace {

class ScenePanel : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini left behind
    io.DisplaySize = ImVec2(800, 4000);
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override { ImGui::DestroyContext(); }

  // One frame of the panels; `open` opens every group's header first.
  std::vector<std::string> draw(Scene& scene, bool open) {
    std::vector<std::string> drawn;
    ImGui::NewFrame();
    ImGui::SetNextWindowSize(ImVec2(600, 3900));
    ImGui::Begin("test");
    if (open)
      for (const SceneKeyGroup& g : scene_key_groups())
        ImGui::GetStateStorage()->SetInt(ImGui::GetID(g.title.c_str()), 1);
    draw_scene_panels(scene, &drawn);
    int view = 0;
    draw_debug_view_combo(view);
    ImGui::End();
    ImGui::Render();
    return drawn;
  }
};

TEST_F(ScenePanel, EveryKeyHasAWidget) {
  Scene scene = scene_defaults();
  std::vector<std::string> drawn = draw(scene, true);
  std::vector<std::string> keys;
  for (const SceneKey& k : scene_keys()) keys.push_back(k.key);
  EXPECT_EQ(drawn, keys);
  EXPECT_NE(std::find(drawn.begin(), drawn.end(), "path.yaw_dps"), drawn.end());
}

TEST_F(ScenePanel, EveryKeyResetsToItsDefault) {
  Scene scene = scene_defaults();
  for (const SceneKey& k : scene_keys()) {
    EXPECT_TRUE(scene_key_at_default(scene, k)) << k.key;
    switch (k.type) {
      case SceneKeyType::Number:
      case SceneKeyType::Integer:
        *scene_number(scene, k.key) = float(k.default_number == k.max ? k.min : k.max);
        break;
      case SceneKeyType::Switch:
        *scene_switch(scene, k.key) = !k.default_switch;
        break;
      case SceneKeyType::Text:
        *scene_text(scene, k.key) = "other.png";
        break;
    }
    EXPECT_FALSE(scene_key_at_default(scene, k)) << k.key;
  }
  draw(scene, true);  // every key's reset button drawn (reset needs a click, not a frame)
  for (const SceneKey& k : scene_keys()) reset_scene_key(scene, k);
  EXPECT_EQ(scene_to_json(scene), scene_to_json(scene_defaults()));
}

TEST_F(ScenePanel, OnlyTheCloudsGroupStartsOpen) {
  Scene scene = scene_defaults();
  std::vector<std::string> drawn = draw(scene, false);
  ASSERT_FALSE(drawn.empty());
  for (const std::string& key : drawn) EXPECT_EQ(key.rfind("clouds.", 0), 0u) << key;
}

}  // namespace
}  // namespace nimbus
