// The demo's scripted input (--input): a script's lines become the same InputDevice events as
// GLFW's callbacks, on the frames they name; a bad line is an error naming the file and line.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "ui/input_script.h"
#include "ui/key_bindings.h"
#include "window/input_device.h"

namespace nimbus {
namespace {

TEST(InputScript, EventsArriveOnTheirFrames) {
  InputScript s = InputScript::parse(
      "# fly a little, then hide the panel\n"
      "2 key W down\n"
      "0 move 100 50\n"
      "\n"
      "1 button right down\n"
      "1 move 110 40\n"
      "3 key W up\n"
      "3 key F1 tap\n"
      "4 drop scenes/rain.json\n"
      "4 preset sunset\n"
      "5 print panel\n",
      "s.txt");
  InputDevice d;
  EXPECT_TRUE(s.apply(0, d).empty());
  EXPECT_EQ(d.x(), 100);
  d.end_frame();
  s.apply(1, d);
  EXPECT_TRUE(d.button_held(GLFW_MOUSE_BUTTON_RIGHT));
  EXPECT_EQ(d.dx(), 10);
  EXPECT_EQ(d.dy(), -10);
  d.end_frame();
  EXPECT_EQ(d.dx(), 0);
  s.apply(2, d);
  EXPECT_TRUE(d.held(GLFW_KEY_W));
  EXPECT_TRUE(d.pressed(GLFW_KEY_W));
  d.end_frame();
  EXPECT_TRUE(d.held(GLFW_KEY_W));
  EXPECT_FALSE(d.pressed(GLFW_KEY_W));  // a press is seen on one frame only
  s.apply(3, d);
  EXPECT_FALSE(d.held(GLFW_KEY_W));
  EXPECT_TRUE(d.pressed(GLFW_KEY_F1));
  d.end_frame();
  std::vector<std::string> commands = s.apply(4, d);
  EXPECT_FALSE(d.held(GLFW_KEY_F1));  // the tap's release
  EXPECT_EQ(d.dropped(), std::vector<std::string>{"scenes/rain.json"});
  EXPECT_EQ(commands, std::vector<std::string>{"preset sunset"});
  d.end_frame();
  EXPECT_TRUE(d.dropped().empty());
  EXPECT_EQ(s.apply(5, d), std::vector<std::string>{"print panel"});
}

// The gallery's painter screenshot is made from a script in docs/gallery (README, "The demo"):
// it still parses, and it still paints (a brush, then a drag with the left button).
TEST(InputScript, TheGallerysPainterScriptParsesAndPaints) {
  const InputScript s =
      InputScript::load(std::string(NIMBUS_SOURCE_DIR) + "/docs/gallery/demo-painter.input");
  ASSERT_FALSE(s.empty());
  const auto& e = s.events();
  const auto brush = std::find_if(
      e.begin(), e.end(), [](const ScriptEvent& ev) { return ev.text.rfind("brush ", 0) == 0; });
  const auto press = std::find_if(e.begin(), e.end(), [](const ScriptEvent& ev) {
    return ev.kind == ScriptEvent::Kind::Button && ev.action == 1;
  });
  ASSERT_NE(brush, e.end());
  ASSERT_NE(press, e.end());
  EXPECT_LT(brush->frame, press->frame) << "the brush is set before the stroke";
}

TEST(InputScript, BadLinesNameTheFileAndLine) {
  auto message = [](const std::string& text) {
    try {
      InputScript::parse(text, "s.txt");
    } catch (const InputScriptError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("1 key W down\nsoon key W down\n"),
            "s.txt:2: wants a frame number first, not 'soon'");
  EXPECT_EQ(message("1 key WW down"), "s.txt:1: unknown key 'WW'");
  EXPECT_EQ(message("1 key W pressed"), "s.txt:1: key wants down, up or tap, not 'pressed'");
  EXPECT_EQ(message("1 button side down"), "s.txt:1: button wants left|right|middle down|up");
  EXPECT_EQ(message("1 move 3"), "s.txt:1: move wants X Y");
  EXPECT_EQ(message("1 jump"),
            "s.txt:1: unknown event 'jump' (key, move, button, scroll, drop, preset, print, "
            "save-weather, save-scene, brush)");
  EXPECT_NE(message("-1 key W down").find("frame number"), std::string::npos);
  EXPECT_EQ(message("1 brush 0 10"), "s.txt:1: brush wants CHANNEL RADIUS STRENGTH SOFTNESS VALUE");
}

TEST(KeyBindings, EveryActionHasOneBindingAndEveryKeyOneAction) {
  std::vector<int> keys;
  for (const KeyBinding& b : key_bindings()) {
    EXPECT_EQ(&binding_of(b.action), &b) << b.keys;  // one row per action
    EXPECT_FALSE(b.what.empty());
    if (b.key >= 0) {
      EXPECT_EQ(std::count(keys.begin(), keys.end(), b.key), 0) << b.keys << " bound twice";
      keys.push_back(b.key);
    } else {
      EXPECT_GE(b.button, 0) << b.keys;
    }
  }
  EXPECT_EQ(key_code("F1"), GLFW_KEY_F1);
  EXPECT_EQ(key_code("F12"), GLFW_KEY_F12);
  EXPECT_EQ(key_code("ESCAPE"), GLFW_KEY_ESCAPE);
  EXPECT_EQ(key_code("C"), GLFW_KEY_C);
  EXPECT_EQ(key_code("F0"), -1);
  EXPECT_EQ(key_code("F01"), -1);
}

}  // namespace
}  // namespace nimbus
