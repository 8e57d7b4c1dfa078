#include "ui/input_script.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ui/key_bindings.h"
#include "window/input_device.h"

namespace nimbus {
namespace {

int button_code(const std::string& name) {
  if (name == "left") return GLFW_MOUSE_BUTTON_LEFT;
  if (name == "right") return GLFW_MOUSE_BUTTON_RIGHT;
  if (name == "middle") return GLFW_MOUSE_BUTTON_MIDDLE;
  return -1;
}

int up_down(const std::string& word) {
  return word == "down" ? 1 : word == "up" ? 0 : -1;
}

}  // namespace

InputScript InputScript::parse(const std::string& text, const std::string& origin) {
  InputScript script;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::string where = origin + ":" + std::to_string(number) + ": ";
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first[0] == '#') continue;
    ScriptEvent e;
    char* end = nullptr;
    e.frame = std::strtoull(first.c_str(), &end, 10);
    if (*end || first[0] == '-')
      throw InputScriptError(where + "wants a frame number first, not '" + first + "'");
    std::string verb, a, b;
    words >> verb;
    std::string rest;
    std::getline(words >> std::ws, rest);
    std::istringstream args(rest);
    if (verb == "key") {
      args >> a >> b;
      e.kind = ScriptEvent::Key;
      e.code = key_code(a);
      if (e.code < 0) throw InputScriptError(where + "unknown key '" + a + "'");
      if (b == "tap") {
        e.action = 1;
        script.events_.push_back(e);
        e.frame += 1;
        e.action = 0;
      } else if ((e.action = up_down(b)) < 0) {
        throw InputScriptError(where + "key wants down, up or tap, not '" + b + "'");
      }
    } else if (verb == "move") {
      e.kind = ScriptEvent::Move;
      if (!(args >> e.x >> e.y)) throw InputScriptError(where + "move wants X Y");
    } else if (verb == "button") {
      args >> a >> b;
      e.kind = ScriptEvent::Button;
      e.code = button_code(a);
      e.action = up_down(b);
      if (e.code < 0 || e.action < 0)
        throw InputScriptError(where + "button wants left|right|middle down|up");
    } else if (verb == "scroll") {
      e.kind = ScriptEvent::Scroll;
      if (!(args >> e.y)) throw InputScriptError(where + "scroll wants DY");
    } else if (verb == "drop") {
      e.kind = ScriptEvent::Drop;
      e.text = rest;
      if (rest.empty()) throw InputScriptError(where + "drop wants a path");
    } else if (verb == "preset" && !rest.empty()) {
      e.kind = ScriptEvent::Command;
      e.text = "preset " + rest;
    } else if (verb == "print" && (rest == "panel" || rest == "painter")) {
      e.kind = ScriptEvent::Command;
      e.text = "print " + rest;
    } else if ((verb == "save-weather" || verb == "save-scene") && !rest.empty()) {
      e.kind = ScriptEvent::Command;
      e.text = verb + " " + rest;
    } else if (verb == "brush") {
      float v[5];
      if (!(args >> v[0] >> v[1] >> v[2] >> v[3] >> v[4]))
        throw InputScriptError(where + "brush wants CHANNEL RADIUS STRENGTH SOFTNESS VALUE");
      e.kind = ScriptEvent::Command;
      e.text = "brush " + rest;
    } else {
      throw InputScriptError(
          where + "unknown event '" + verb +
          "' (key, move, button, scroll, drop, preset, print, save-weather, save-scene, brush)");
    }
    script.events_.push_back(e);
  }
  std::stable_sort(script.events_.begin(), script.events_.end(),
                   [](const ScriptEvent& x, const ScriptEvent& y) { return x.frame < y.frame; });
  return script;
}

InputScript InputScript::load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputScriptError(path.string() + ": cannot read the input script");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

std::vector<std::string> InputScript::apply(uint64_t frame, InputDevice& device) const {
  std::vector<std::string> commands;
  for (const ScriptEvent& e : events_) {
    if (e.frame != frame) continue;
    switch (e.kind) {
      case ScriptEvent::Key:
        device.key(e.code, e.action);
        break;
      case ScriptEvent::Move:
        device.cursor(e.x, e.y);
        break;
      case ScriptEvent::Button:
        device.button(e.code, e.action);
        break;
      case ScriptEvent::Scroll:
        device.scroll(e.y);
        break;
      case ScriptEvent::Drop:
        device.drop({e.text});
        break;
      case ScriptEvent::Command:
        commands.push_back(e.text);
        break;
    }
  }
  return commands;
}

}  // namespace nimbus
