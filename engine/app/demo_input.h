// The demo's key and mouse handling, dispatched on the one binding table (ui/key_bindings.h).
#pragma once

#include <string>

#include "app/demo_state.h"
#include "window/input_device.h"

struct GLFWwindow;

namespace nimbus {

struct InputFocus {
  bool ui_mouse = false;  // Dear ImGui wants the mouse (over a panel): no look or sun drags
  bool ui_keys = false;   // a text field has the keyboard: no bindings
};

// Applies this frame's input (`dt` seconds since the last): flying, looking, orbiting, the sun
// drag and the pressed-key actions; advances the scene time when `advance_time` and not paused.
void handle_input(GLFWwindow* window, const InputDevice& input, InputFocus focus, float dt,
                  bool advance_time, DemoState& state);

// Orbit on (about the point the orbit's distance ahead of the camera) or off.
void set_orbit(DemoState& state, bool on);

// The camera as a scene file's "camera" object, for pasting into a scene.
std::string camera_json(const Scene& scene);

}  // namespace nimbus
