#include "window/input_device.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace nimbus {
namespace {

InputDevice* device_of(GLFWwindow* w) {
  return static_cast<InputDevice*>(glfwGetWindowUserPointer(w));
}

}  // namespace

void InputDevice::install(GLFWwindow* window) {
  static_assert(k_keys == GLFW_KEY_LAST + 1 && k_buttons == GLFW_MOUSE_BUTTON_LAST + 1);
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(
      window, [](GLFWwindow* w, int key, int, int action, int) { device_of(w)->key(key, action); });
  glfwSetCursorPosCallback(window,
                           [](GLFWwindow* w, double x, double y) { device_of(w)->cursor(x, y); });
  glfwSetMouseButtonCallback(
      window, [](GLFWwindow* w, int b, int action, int) { device_of(w)->button(b, action); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) { device_of(w)->scroll(dy); });
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    device_of(w)->drop(std::vector<std::string>(paths, paths + count));
  });
}

void InputDevice::key(int key, int action) {
  if (key < 0 || key >= k_keys || action == GLFW_REPEAT) return;
  const bool now = action == GLFW_PRESS;
  if (now && !down_[size_t(key)]) pressed_[size_t(key)] = true;
  down_[size_t(key)] = now;
}

void InputDevice::cursor(double x, double y) {
  if (!cursor_known_) frame_x_ = x, frame_y_ = y;  // the first position is no movement
  cursor_known_ = true;
  x_ = x;
  y_ = y;
}

void InputDevice::button(int b, int action) {
  if (b >= 0 && b < k_buttons) buttons_[size_t(b)] = action == GLFW_PRESS;
}

void InputDevice::scroll(double dy) {
  scroll_ += dy;
}

void InputDevice::drop(std::vector<std::string> paths) {
  for (std::string& p : paths) dropped_.push_back(std::move(p));
}

void InputDevice::end_frame() {
  pressed_.fill(false);
  frame_x_ = x_;
  frame_y_ = y_;
  scroll_ = 0;
  dropped_.clear();
}

}  // namespace nimbus
