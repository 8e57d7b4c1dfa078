#include "app/demo_painter.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace nimbus {
namespace {

constexpr int k_preview_cells = 64;  // cells a side of the map's preview
const char* const k_channels[] = {"coverage (R)", "precipitation (G)", "type (B)"};
const char* const k_shows[] = {"coverage", "precipitation", "type", "all (RGB)"};

// The preview: each cell the texel at its centre, one channel as grey or all three as colour.
void draw_map(ImDrawList* draw, ImVec2 origin, float side, const Rgba8Image& map, int show) {
  const float cell = side / float(k_preview_cells);
  for (int cy = 0; cy < k_preview_cells; ++cy)
    for (int cx = 0; cx < k_preview_cells; ++cx) {
      const uint32_t x = uint32_t((cx + 0.5f) / k_preview_cells * float(map.width));
      const uint32_t y = uint32_t((cy + 0.5f) / k_preview_cells * float(map.height));
      const uint8_t* t = &map.pixels[(size_t(y) * map.width + x) * 4];
      const ImU32 colour =
          show < 3 ? IM_COL32(t[show], t[show], t[show], 255) : IM_COL32(t[0], t[1], t[2], 255);
      const ImVec2 a(origin.x + float(cx) * cell, origin.y + float(cy) * cell);
      draw->AddRectFilled(a, ImVec2(a.x + cell + 0.5f, a.y + cell + 0.5f), colour);
    }
}

}  // namespace

void draw_painter(float scale, DemoState& state) {
  Painter& p = state.painter;
  if (!p.open) return;
  const ImGuiViewport* view = ImGui::GetMainViewport();
  const float margin = 10 * scale;
  const float side = std::clamp(std::min(view->Size.x, view->Size.y) * 0.5f, 64.0f, 256 * scale);
  ImGui::SetNextWindowPos(ImVec2(view->Size.x - margin, margin), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::Begin("Weather map (M)", &p.open, ImGuiWindowFlags_AlwaysAutoResize);
  if (!p.canvas.loaded()) {
    ImGui::TextUnformatted("reading the map...");
    ImGui::End();
    return;
  }
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("map", ImVec2(side, side));
  const bool painting = ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw_map(draw, origin, side, p.canvas.map(), p.show);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const float u = (mouse.x - origin.x) / side, v = (mouse.y - origin.y) / side;
  if (painting) {
    if (!p.canvas.in_stroke()) p.canvas.begin_stroke();
    p.canvas.dab(std::clamp(u, 0.0f, 1.0f), std::clamp(v, 0.0f, 1.0f), p.brush);
  } else if (p.canvas.in_stroke()) {
    p.canvas.end_stroke();
  }
  if (hovered || painting)
    draw->AddCircle(mouse, p.brush.radius / float(p.canvas.map().width) * side,
                    IM_COL32(255, 255, 0, 255), 32, 1.5f * scale);
  ImGui::PushItemWidth(ImGui::GetFontSize() * 9);
  ImGui::Combo("paint", &p.brush.channel, k_channels, 3);
  ImGui::Combo("show", &p.show, k_shows, 4);
  ImGui::SliderFloat("size (texels)", &p.brush.radius, 1.0f, 256.0f, "%.0f",
                     ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("strength", &p.brush.strength, 0.01f, 1.0f, "%.2f");
  ImGui::SliderFloat("soft edge", &p.brush.softness, 0.0f, 1.0f, "%.2f");
  ImGui::SliderFloat("value", &p.brush.value, 0.0f, 1.0f, "%.2f");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("what the brush paints toward: 0 clears, 1 fills");
  ImGui::BeginDisabled(p.canvas.undo_depth() == 0);
  if (ImGui::Button("Undo (U)")) p.canvas.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Save map")) save_painted_weather(state, p.path);
  ImGui::InputText("png", p.path, sizeof p.path);
  ImGui::PopItemWidth();
  if (p.print_rect) {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    std::printf("painter: window %.0f %.0f %.0f %.0f map %.0f %.0f %.0f\n", pos.x, pos.y, size.x,
                size.y, origin.x, origin.y, side);
    std::fflush(stdout);
    p.print_rect = false;
  }
  ImGui::End();
}

}  // namespace nimbus
