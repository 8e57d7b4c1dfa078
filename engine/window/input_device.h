// The demo's input as one state: keys held, keys pressed since the last frame, the cursor, the
// mouse buttons, scroll and dropped files. GLFW's callbacks feed it (install()), and so does a
// test script (ui/input_script.h) through the same calls, so scripted and real input take the
// same path to the handlers; nothing else reads GLFW's key or mouse state.
#pragma once

#include <array>
#include <string>
#include <vector>

struct GLFWwindow;

namespace nimbus {

class InputDevice {
 public:
  static constexpr int k_keys = 349;   // GLFW_KEY_LAST + 1
  static constexpr int k_buttons = 8;  // GLFW_MOUSE_BUTTON_LAST + 1

  // Sets GLFW's key, cursor, button, scroll and drop callbacks of `window` to feed this device.
  // Call before Dear ImGui's GLFW backend installs its own: that one chains to these.
  void install(GLFWwindow* window);

  // action: 1 press, 0 release (GLFW_PRESS, GLFW_RELEASE); repeats (2) change nothing.
  void key(int key, int action);
  void cursor(double x, double y);
  void button(int button, int action);
  void scroll(double dy);
  void drop(std::vector<std::string> paths);

  bool held(int key) const { return key >= 0 && key < k_keys && down_[size_t(key)]; }
  bool button_held(int b) const { return b >= 0 && b < k_buttons && buttons_[size_t(b)]; }
  // Whether `key` went down since the last end_frame().
  bool pressed(int key) const { return key >= 0 && key < k_keys && pressed_[size_t(key)]; }
  double x() const { return x_; }
  double y() const { return y_; }
  // Cursor movement and scroll since the last end_frame().
  double dx() const { return x_ - frame_x_; }
  double dy() const { return y_ - frame_y_; }
  double scrolled() const { return scroll_; }
  // Files dropped since the last end_frame(), in order.
  const std::vector<std::string>& dropped() const { return dropped_; }

  // Forgets this frame's presses, movement, scroll and drops (keeps what is held).
  void end_frame();

 private:
  std::array<bool, k_keys> down_{}, pressed_{};
  std::array<bool, k_buttons> buttons_{};
  double x_ = 0, y_ = 0, frame_x_ = 0, frame_y_ = 0, scroll_ = 0;
  bool cursor_known_ = false;
  std::vector<std::string> dropped_;
};

}  // namespace nimbus
