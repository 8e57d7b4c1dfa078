// Every key and mouse binding of the demo, in one table: the input handler dispatches on it and
// the help overlay (H) lists it, so the two cannot disagree.
#pragma once

#include <string>
#include <vector>

namespace nimbus {

// Held: the Fly* keys, Faster (x10 speed), Slower (x0.1); mouse drags: Look, MoveSun; the rest
// act once when pressed.
enum class DemoAction {
  FlyForward,
  FlyBack,
  FlyLeft,
  FlyRight,
  FlyUp,
  FlyDown,
  Faster,
  Slower,
  Look,
  MoveSun,
  Orbit,
  PauseTime,
  TogglePanel,
  ToggleHelp,
  TogglePainter,
  UndoPaint,
  PrintCamera,
  Screenshot,
  Quit,  // pressed
};

struct KeyBinding {
  DemoAction action;
  int key;           // GLFW_KEY_*, or -1 for a mouse binding
  int button;        // GLFW_MOUSE_BUTTON_* for a drag, else -1
  int modifier_key;  // a key that must be held with the button (-1: none)
  std::string keys;  // as the overlay writes it: "W", "right drag"
  std::string what;  // what it does
};

const std::vector<KeyBinding>& key_bindings();
// The binding of `action` (every action has exactly one).
const KeyBinding& binding_of(DemoAction action);

// GLFW key code for a name as the overlay and input scripts write it ("W", "F1", "ESCAPE",
// "LEFT_SHIFT", "0"); -1 for an unknown name.
int key_code(const std::string& name);

}  // namespace nimbus
