#include "app/demo_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "app/demo_input.h"
#include "io/atomic_file.h"
#include "ui/key_bindings.h"
#include "ui/profile_plot.h"
#include "ui/scene_changes.h"
#include "ui/scene_panel.h"
#include "ui/solar_position.h"
#include "vk/context.h"
#include "window/window.h"

namespace nimbus {
namespace {

void tooltip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void draw_scene_section(DemoState& state) {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::vector<std::string> names = embedded_scene_names();
  const char* shown = state.preset >= 0 ? names[size_t(state.preset)].c_str() : "(choose)";
  if (ImGui::BeginCombo("preset", shown)) {
    for (size_t i = 0; i < names.size(); ++i)
      if (ImGui::Selectable(names[i].c_str(), int(i) == state.preset)) load_preset(state, names[i]);
    ImGui::EndCombo();
  }
  tooltip("the shipped scenes; or drop a scene .json (or a weather .png/.exr) on the window");
  ImGui::InputText("file", state.save_path, sizeof state.save_path);
  if (ImGui::Button("Save as")) {
    save_scene_as(state, state.save_path);
  }
  tooltip("writes the keys that differ from the defaults");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) {
    *state.live = state.defaults;
    state.painter.discard();
  }
  tooltip("back to the scene the demo started with");
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) state.shot.pending = true;
}

void draw_time_section(DemoState& state) {
  if (!ImGui::CollapsingHeader("Time of day")) return;
  TimeOfDay& t = state.time_of_day;
  bool changed = ImGui::Checkbox("sun from the time of day", &t.drive_sun);
  changed |= ImGui::SliderFloat("time (h)", &t.hours, 0.0f, 24.0f, "%.2f");
  changed |= ImGui::SliderInt("date", &t.day, 1, 365, day_of_year_label(t.day));
  changed |= ImGui::SliderFloat("latitude (degrees)", &t.latitude_deg, -90.0f, 90.0f, "%.1f");
  tooltip("north positive; time is local solar time (NOAA's solar position)");
  if (changed) t.drive_sun = true;
  ImGui::Checkbox("play the day", &t.playing);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5);
  ImGui::SliderFloat("h/s", &t.rate_hps, 0.01f, 4.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  ImGui::Checkbox("pause time and wind (P)", &state.paused);
}

void draw_camera_section(DemoState& state) {
  if (!ImGui::CollapsingHeader("Fly and orbit")) return;
  ImGui::SliderFloat("fly speed (m/s)", &state.fly_speed_mps, 1.0f, 20000.0f, "%.0f",
                     ImGuiSliderFlags_Logarithmic);
  tooltip("WASD, E/Q up and down; Shift x10, Ctrl x0.1");
  bool orbit = state.orbit.on;
  if (ImGui::Checkbox("orbit (O)", &orbit)) set_orbit(state, orbit);
  ImGui::SliderFloat("orbit distance (m)", &state.orbit.distance_m, 200.0f, 50000.0f, "%.0f",
                     ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("orbit rate (degrees/s)", &state.orbit.rate_dps, -90.0f, 90.0f, "%.1f");
  if (ImGui::Button("Print camera (C)")) {
    std::printf("%s\n", camera_json(*state.live).c_str());
    std::fflush(stdout);
  }
}

// The colour of pass `i` of `n` in the stacked plot: hues around the wheel.
ImU32 pass_colour(size_t i, size_t n) {
  float r, g, b;
  ImGui::ColorConvertHSVtoRGB(float(i) / float(std::max<size_t>(n, 1)), 0.6f, 0.9f, r, g, b);
  return ImGui::GetColorU32(ImVec4(r, g, b, 1));
}

// Per-pass GPU time of the last frames as stacked columns (oldest left), each pass's colour
// named in the legend with its last and mean time.
void draw_timing_section(DemoState& state) {
  if (!ImGui::CollapsingHeader("Timing", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (state.timings.empty()) return ImGui::TextUnformatted("(no frame timed yet)");
  const FrameTiming& last = state.timings.back();
  double peak = 0, mean_total = 0;
  for (const FrameTiming& t : state.timings)
    peak = std::max(peak, t.gpu_ms), mean_total += t.gpu_ms;
  mean_total /= double(state.timings.size());
  ImGui::Text("GPU frame %.1f ms, mean %.1f", last.gpu_ms, mean_total);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("over the last %zu frames; the columns stack each pass's time",
                      state.timings.size());
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetFontSize() * 5;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height),
                      ImGui::GetColorU32(ImGuiCol_FrameBg));
  const float column = width / float(DemoState::k_timing_history);
  const size_t passes = last.passes.size();
  for (size_t f = 0; f < state.timings.size(); ++f) {
    const FrameTiming& t = state.timings[f];
    const float x = origin.x + width - float(state.timings.size() - f) * column;
    float y = origin.y + height;
    for (size_t p = 0; p < t.passes.size(); ++p) {
      const float h = float(t.passes[p].gpu_ms / std::max(peak, 1e-6)) * height;
      draw->AddRectFilled(ImVec2(x, y - h), ImVec2(x + std::max(column, 1.0f), y),
                          pass_colour(t.passes[p].pass, passes));
      y -= h;
    }
  }
  ImGui::Dummy(ImVec2(width, height));
  ImGui::TextDisabled("%-20s %7s %7s", "pass (ms)", "last", "mean");
  for (const PassTiming& p : last.passes) {
    double sum = 0;
    size_t n = 0;
    for (const FrameTiming& t : state.timings)
      for (const PassTiming& q : t.passes)
        if (q.pass == p.pass) sum += q.gpu_ms, ++n;
    ImGui::ColorButton(
        ("##" + p.name).c_str(), ImGui::ColorConvertU32ToFloat4(pass_colour(p.pass, passes)),
        ImGuiColorEditFlags_NoTooltip, ImVec2(ImGui::GetFontSize(), ImGui::GetFontSize()));
    ImGui::SameLine();
    ImGui::Text("%-18.18s %7.2f %7.2f", p.name.c_str(), p.gpu_ms, n ? sum / double(n) : 0.0);
  }
  const gpu::CloudCounters& c = state.counters;
  ImGui::Text("rays %u, steps %u", c.rays, c.steps);
  ImGui::Text("density samples %u", c.density_samples);
  ImGui::Text("cheap samples %u, light %u, light volume %u", c.cheap_samples, c.light_samples,
              c.volume_samples);
}

void draw_help(float scale, DemoState& state) {
  const ImGuiViewport* view = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(view->Size.x * 0.5f, view->Size.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Keys (H closes)", &state.show_help,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("bindings", 2, ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed, 120 * scale);
    ImGui::TableSetupColumn("does");
    for (const KeyBinding& b : key_bindings()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(b.keys.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(b.what.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace

void draw_demo_ui(const Context& context, const Window& window, float scale, DemoState& state) {
  if (state.show_help) draw_help(scale, state);
  if (!state.show_panel) {
    if (state.print_panel) std::printf("panel: hidden\n");
    state.print_panel = false;
    return;
  }
  const float margin = 10 * scale;
  ImGui::SetNextWindowPos(ImVec2(margin, margin), ImGuiCond_FirstUseEver);
  // At most 45% of a small window's width (a 320-wide test window), never under 200 pixels.
  const float width =
      std::min(k_panel_width * scale, std::max(0.45f * float(window.extent().width), 200.0f));
  ImGui::SetNextWindowSize(ImVec2(width, float(window.extent().height) - 2 * margin),
                           ImGuiCond_FirstUseEver);
  ImGui::Begin("Nimbus (F1 hides, H for keys)");
  ImGui::PushItemWidth(ImGui::GetFontSize() * 9);  // leaves room for the longest label
  ImGui::TextUnformatted(context.device_name().c_str());
  draw_scene_section(state);
  draw_time_section(state);
  draw_camera_section(state);
  draw_scene_panels(*state.live);
  draw_profile_plot(*state.live);
  if (ImGui::CollapsingHeader("Debug view")) draw_debug_view_combo(state.view);
  draw_timing_section(state);
  ImGui::PopItemWidth();
  if (state.print_panel) {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    std::printf("panel: %.0f %.0f %.0f %.0f\n", pos.x, pos.y, size.x, size.y);
    std::fflush(stdout);
    state.print_panel = false;
  }
  ImGui::End();
}

}  // namespace nimbus
