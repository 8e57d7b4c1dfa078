// Dear ImGui editors generated from the scene key table: a collapsing header per key group
// (scene_key_groups(): camera, path, sun, ...), and in it a widget per key, labelled with the
// key's label and unit, with its meaning, range and default as the tooltip, and a reset button
// beside every key that differs from its default.
#pragma once

#include <string>
#include <vector>

#include "io/scene.h"

namespace nimbus {

// Draws every group inside the current ImGui window; returns true when a value changed.
// `keys_drawn` (for tests) receives the key of every widget drawn, in order.
bool draw_scene_panels(Scene& scene, std::vector<std::string>* keys_drawn = nullptr);

// One key's widget (slider, integer slider, checkbox or text field); true when it changed.
bool draw_scene_key(Scene& scene, const SceneKey& key);

// Whether `key` holds its table default in `scene`; puts it back there.
bool scene_key_at_default(Scene& scene, const SceneKey& key);
void reset_scene_key(Scene& scene, const SceneKey& key);

// A combo of the debug views (debug_view_labels()); `view` is the NIMBUS_VIEW_* value.
bool draw_debug_view_combo(int& view);

}  // namespace nimbus
