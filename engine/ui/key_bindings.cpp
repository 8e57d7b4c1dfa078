#include "ui/key_bindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>

namespace nimbus {

const std::vector<KeyBinding>& key_bindings() {
  using A = DemoAction;
  static const std::vector<KeyBinding> table = {
      {A::FlyForward, GLFW_KEY_W, -1, -1, "W", "fly forward"},
      {A::FlyBack, GLFW_KEY_S, -1, -1, "S", "fly back"},
      {A::FlyLeft, GLFW_KEY_A, -1, -1, "A", "fly left"},
      {A::FlyRight, GLFW_KEY_D, -1, -1, "D", "fly right"},
      {A::FlyUp, GLFW_KEY_E, -1, -1, "E", "climb"},
      {A::FlyDown, GLFW_KEY_Q, -1, -1, "Q", "descend"},
      {A::Faster, GLFW_KEY_LEFT_SHIFT, -1, -1, "Shift", "held: fly 10x faster"},
      {A::Slower, GLFW_KEY_LEFT_CONTROL, -1, -1, "Ctrl", "held: fly 10x slower"},
      {A::Look, -1, GLFW_MOUSE_BUTTON_RIGHT, -1, "right drag",
       "look around (orbit: turn about the pivot)"},
      {A::MoveSun, -1, GLFW_MOUSE_BUTTON_LEFT, GLFW_KEY_LEFT_ALT, "Alt + left drag",
       "move the sun"},
      {A::Orbit, GLFW_KEY_O, -1, -1, "O", "orbit: circle a point ahead of the camera"},
      {A::PauseTime, GLFW_KEY_P, -1, -1, "P", "pause / play time and wind"},
      {A::TogglePanel, GLFW_KEY_F1, -1, -1, "F1", "hide / show the panel"},
      {A::ToggleHelp, GLFW_KEY_H, -1, -1, "H", "this help"},
      {A::TogglePainter, GLFW_KEY_M, -1, -1, "M",
       "weather-map painter (left drag on the map paints)"},
      {A::UndoPaint, GLFW_KEY_U, -1, -1, "U", "undo the last painted stroke"},
      {A::PrintCamera, GLFW_KEY_C, -1, -1, "C", "print the camera as scene JSON to the terminal"},
      {A::Screenshot, GLFW_KEY_F12, -1, -1, "F12", "save a screenshot"},
      {A::Quit, GLFW_KEY_ESCAPE, -1, -1, "Esc", "quit"},
  };
  return table;
}

const KeyBinding& binding_of(DemoAction action) {
  for (const KeyBinding& b : key_bindings())
    if (b.action == action) return b;
  throw std::logic_error("an action without a binding");
}

int key_code(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'F') {
    int n = std::atoi(name.c_str() + 1);
    if (n >= 1 && n <= 25 && std::to_string(n) == name.substr(1)) return GLFW_KEY_F1 + n - 1;
  }
  static const std::pair<const char*, int> named[] = {
      {"ESCAPE", GLFW_KEY_ESCAPE},         {"SPACE", GLFW_KEY_SPACE},
      {"ENTER", GLFW_KEY_ENTER},           {"TAB", GLFW_KEY_TAB},
      {"LEFT_SHIFT", GLFW_KEY_LEFT_SHIFT}, {"LEFT_CONTROL", GLFW_KEY_LEFT_CONTROL},
      {"LEFT_ALT", GLFW_KEY_LEFT_ALT},     {"BACKSPACE", GLFW_KEY_BACKSPACE},
  };
  for (const auto& [n, code] : named)
    if (name == n) return code;
  return -1;
}

}  // namespace nimbus
