#include "app/demo_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "renderer/frame_params.h"
#include "ui/key_bindings.h"
#include "ui/solar_position.h"

namespace nimbus {
namespace {

constexpr float k_look_deg_per_px = 0.15f, k_sun_deg_per_px = 0.2f;

bool held(const InputDevice& in, DemoAction a) {
  return in.held(binding_of(a).key);
}

bool pressed(const InputDevice& in, DemoAction a) {
  return in.pressed(binding_of(a).key);
}

bool dragging(const InputDevice& in, DemoAction a) {
  const KeyBinding& b = binding_of(a);
  return in.button_held(b.button) && (b.modifier_key < 0 || in.held(b.modifier_key));
}

// Puts the camera on its orbit: `distance` back from the pivot along the view's heading.
void place_on_orbit(Scene& live, const Orbit& orbit) {
  const glm::vec3 forward = compass_direction(live.camera.yaw_deg, 0);
  live.camera.east_km = orbit.pivot_east_km - forward.x * orbit.distance_m / 1000.0f;
  live.camera.north_km = orbit.pivot_north_km + forward.z * orbit.distance_m / 1000.0f;
}

}  // namespace

std::string camera_json(const Scene& scene) {
  nlohmann::ordered_json doc;
  doc["camera"] = nlohmann::ordered_json::parse(scene_to_json(scene))["camera"];
  return doc.dump(2);
}

void set_orbit(DemoState& state, bool on) {
  if (on && !state.orbit.on) {  // circle the point `distance` ahead
    const Scene& live = *state.live;
    const glm::vec3 forward = compass_direction(live.camera.yaw_deg, 0);
    state.orbit.pivot_east_km = live.camera.east_km + forward.x * state.orbit.distance_m / 1000.0f;
    state.orbit.pivot_north_km =
        live.camera.north_km - forward.z * state.orbit.distance_m / 1000.0f;
  }
  state.orbit.on = on;
}

void handle_input(GLFWwindow* window, const InputDevice& in, InputFocus focus, float dt,
                  bool advance_time, DemoState& state) {
  Scene& live = *state.live;
  const bool drag_sun = !focus.ui_mouse && dragging(in, DemoAction::MoveSun);
  if (!focus.ui_mouse && dragging(in, DemoAction::Look)) {
    live.camera.yaw_deg += float(in.dx()) * k_look_deg_per_px;
    live.camera.pitch_deg =
        std::clamp(live.camera.pitch_deg - float(in.dy()) * k_look_deg_per_px, -89.0f, 89.0f);
  }
  if (drag_sun) {
    live.sun.azimuth_deg += float(in.dx()) * k_sun_deg_per_px;
    live.sun.elevation_deg =
        std::clamp(live.sun.elevation_deg - float(in.dy()) * k_sun_deg_per_px, -10.0f, 90.0f);
    state.time_of_day.drive_sun = false;  // the drag wins over the time of day
  }
  if (!focus.ui_keys) {
    float speed = state.fly_speed_mps;
    if (held(in, DemoAction::Faster)) speed *= 10;
    if (held(in, DemoAction::Slower)) speed *= 0.1f;
    const float ahead =
        float(held(in, DemoAction::FlyForward)) - float(held(in, DemoAction::FlyBack));
    const float aside =
        float(held(in, DemoAction::FlyRight)) - float(held(in, DemoAction::FlyLeft));
    const float up = float(held(in, DemoAction::FlyUp)) - float(held(in, DemoAction::FlyDown));
    if (state.orbit.on) {
      // W/S move toward and away from the pivot, A/D go round it.
      state.orbit.distance_m =
          std::clamp(state.orbit.distance_m - ahead * speed * dt, 200.0f, 50000.0f);
      live.camera.yaw_deg += aside * speed * dt / state.orbit.distance_m * 57.2958f;
    } else {
      const glm::vec3 forward = compass_direction(live.camera.yaw_deg, 0);
      const glm::vec3 right = compass_direction(live.camera.yaw_deg + 90, 0);
      const glm::vec3 move = forward * ahead + right * aside;
      live.camera.east_km += move.x * speed * dt / 1000.0f;
      live.camera.north_km -= move.z * speed * dt / 1000.0f;
    }
    live.camera.altitude_m = std::clamp(live.camera.altitude_m + up * speed * dt, 0.0f, 12000.0f);
    if (pressed(in, DemoAction::Orbit)) set_orbit(state, !state.orbit.on);
    if (pressed(in, DemoAction::PauseTime)) state.paused = !state.paused;
    if (pressed(in, DemoAction::TogglePanel)) state.show_panel = !state.show_panel;
    if (pressed(in, DemoAction::ToggleHelp)) state.show_help = !state.show_help;
    if (pressed(in, DemoAction::TogglePainter)) state.painter.open = !state.painter.open;
    if (pressed(in, DemoAction::UndoPaint)) state.painter.canvas.undo();
    if (pressed(in, DemoAction::Screenshot)) state.shot.pending = true;
    if (pressed(in, DemoAction::PrintCamera)) {
      std::printf("%s\n", camera_json(live).c_str());
      std::fflush(stdout);
    }
    if (pressed(in, DemoAction::Quit)) glfwSetWindowShouldClose(window, 1);
  }
  if (state.orbit.on) {
    live.camera.yaw_deg += state.orbit.rate_dps * dt;
    live.camera.yaw_deg = std::remainder(live.camera.yaw_deg, 360.0f);
    place_on_orbit(live, state.orbit);
  }
  TimeOfDay& day = state.time_of_day;
  if (!state.paused && advance_time) {
    live.time_s = std::min(live.time_s + dt, 1e6f);
    if (day.playing && day.drive_sun) day.hours = std::fmod(day.hours + day.rate_hps * dt, 24.0f);
  }
  if (day.drive_sun) {
    const SunPosition sun = solar_position(day.hours, day.day, day.latitude_deg);
    live.sun.elevation_deg = std::clamp(sun.elevation_deg, -10.0f, 90.0f);
    live.sun.azimuth_deg = sun.azimuth_deg;
  }
}

}  // namespace nimbus
