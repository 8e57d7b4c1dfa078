// The demo's Dear ImGui windows: the authoring panel (scene, presets, time of day, camera, every
// scene key, debug view, timing), hidden with F1, and the help overlay (H).
#pragma once

#include "app/demo_state.h"

namespace nimbus {

class Context;
class Window;

// Draws this frame's windows; `scale` is the UI's content scale. With state.print_panel the
// panel's rectangle is printed ("panel: X Y W H", window pixels) and the flag cleared.
void draw_demo_ui(const Context& context, const Window& window, float scale, DemoState& state);

// The panel's width at content scale 1 (pixels): about a quarter of a 1280-wide window.
constexpr float k_panel_width = 330;

}  // namespace nimbus
