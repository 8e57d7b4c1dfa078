// The weather-map painter window (M): the map as the clouds see it, painted with the mouse.
#pragma once

#include "app/demo_state.h"

namespace nimbus {

// Draws the painter when open: the map (a 64x64 preview of it), the brush under the cursor,
// and the brush, undo and save controls; left-dragging on the map paints. With
// state.painter.print_rect the window's and the map view's rectangles are printed
// ("painter: window X Y W H map X Y SIDE", window pixels) and the flag cleared.
void draw_painter(float scale, DemoState& state);

}  // namespace nimbus
