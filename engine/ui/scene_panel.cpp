#include "ui/scene_panel.h"

#include <imgui.h>

#include <cstdio>

#include "renderer/frame_params.h"

namespace nimbus {
namespace {

// "coverage (x)##clouds.coverage": the label and unit shown, the key as the unique widget id.
std::string widget_label(const SceneKey& k) {
  const bool show_unit = !k.unit.empty() && k.type != SceneKeyType::Switch;
  return k.label + (show_unit ? " (" + k.unit + ")" : "") + "##" + k.key;
}

// Ranges wider than this get a drag field: a slider could not hit a value exactly.
constexpr double k_slider_span = 1e4;

}  // namespace

bool scene_key_at_default(Scene& scene, const SceneKey& k) {
  switch (k.type) {
    case SceneKeyType::Number:
    case SceneKeyType::Integer:
      return *scene_number(scene, k.key) == float(k.default_number);
    case SceneKeyType::Switch:
      return *scene_switch(scene, k.key) == k.default_switch;
    case SceneKeyType::Text:
      return *scene_text(scene, k.key) == k.default_text;
  }
  return true;
}

void reset_scene_key(Scene& scene, const SceneKey& k) {
  switch (k.type) {
    case SceneKeyType::Number:
    case SceneKeyType::Integer:
      *scene_number(scene, k.key) = float(k.default_number);
      break;
    case SceneKeyType::Switch:
      *scene_switch(scene, k.key) = k.default_switch;
      break;
    case SceneKeyType::Text:
      *scene_text(scene, k.key) = k.default_text;
      break;
  }
}

bool draw_scene_key(Scene& scene, const SceneKey& k) {
  const std::string label = widget_label(k);
  bool changed = false;
  switch (k.type) {
    case SceneKeyType::Number: {
      float* v = scene_number(scene, k.key);
      changed = k.max - k.min > k_slider_span
                    ? ImGui::DragFloat(label.c_str(), v, float((k.max - k.min) * 1e-4),
                                       float(k.min), float(k.max))
                    : ImGui::SliderFloat(label.c_str(), v, float(k.min), float(k.max));
      break;
    }
    case SceneKeyType::Integer: {
      float* v = scene_number(scene, k.key);
      int i = int(*v);
      changed = k.max - k.min > k_slider_span
                    ? ImGui::DragInt(label.c_str(), &i, 1.0f, int(k.min), int(k.max))
                    : ImGui::SliderInt(label.c_str(), &i, int(k.min), int(k.max));
      *v = float(i);
      break;
    }
    case SceneKeyType::Switch:
      changed = ImGui::Checkbox(label.c_str(), scene_switch(scene, k.key));
      break;
    case SceneKeyType::Text: {
      std::string* t = scene_text(scene, k.key);
      char buf[512];
      std::snprintf(buf, sizeof buf, "%s", t->c_str());
      if (ImGui::InputText(label.c_str(), buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue)) {
        *t = buf;
        changed = true;
      }
      break;
    }
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", scene_key_tooltip(k).c_str());
  // A reset button only where the value differs, so the panel shows at a glance what was changed.
  if (!scene_key_at_default(scene, k)) {
    ImGui::SameLine();
    if (ImGui::SmallButton(("reset##" + k.key).c_str())) {
      reset_scene_key(scene, k);
      changed = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to %s", scene_key_default(k).c_str());
  }
  return changed;
}

bool draw_scene_panels(Scene& scene, std::vector<std::string>* keys_drawn) {
  bool changed = false;
  for (const SceneKeyGroup& group : scene_key_groups()) {
    const ImGuiTreeNodeFlags flags = group.name == "clouds" ? ImGuiTreeNodeFlags_DefaultOpen : 0;
    if (!ImGui::CollapsingHeader(group.title.c_str(), flags)) continue;
    ImGui::PushID(group.name.c_str());
    for (const SceneKey& k : scene_keys()) {
      if (k.group != group.name) continue;
      changed = draw_scene_key(scene, k) || changed;
      if (keys_drawn) keys_drawn->push_back(k.key);
    }
    ImGui::PopID();
  }
  return changed;
}

bool draw_debug_view_combo(int& view) {
  const std::vector<std::string>& labels = debug_view_labels();
  return ImGui::Combo(
      "view", &view,
      [](void* data, int i, const char** out) {
        *out = (*static_cast<const std::vector<std::string>*>(data))[size_t(i)].c_str();
        return true;
      },
      const_cast<std::vector<std::string>*>(&labels), int(labels.size()));
}

}  // namespace nimbus
