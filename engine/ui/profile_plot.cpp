#include "ui/profile_plot.h"

#include <imgui.h>

#include <string>
#include <vector>

#include "renderer/profile_lut.h"

namespace nimbus {
namespace {
constexpr int k_plot_points = 64;  // heights plotted per genus, bottom (left) to top (right)

struct PlottedTable {
  std::string source;  // folder and clouds.profiles it was read for
  std::string error;
  ProfileTable table;
  std::vector<std::vector<float>> density;  // per genus
};

void reload(PlottedTable& p, const Scene& scene) {
  p = {scene.folder.string() + "|" + scene.clouds.profiles, {}, {}, {}};
  try {
    p.table = scene_profile_table(scene);
  } catch (const SceneError& e) {
    p.error = e.what();
    return;
  }
  const std::vector<uint8_t> lut = bake_profile_lut(p.table);
  for (const CloudGenus& g : p.table.genera) {
    std::vector<float>& line = p.density.emplace_back();
    for (int i = 0; i < k_plot_points; ++i)
      line.push_back(sample_profile_lut(lut, g.type, float(i) / (k_plot_points - 1)).density);
  }
}
}  // namespace

void draw_profile_plot(const Scene& scene) {
  if (!ImGui::CollapsingHeader("Cloud profiles")) return;
  static PlottedTable plotted;
  if (plotted.source != scene.folder.string() + "|" + scene.clouds.profiles) reload(plotted, scene);
  if (!plotted.error.empty()) {
    ImGui::TextWrapped("%s", plotted.error.c_str());
    return;
  }
  ImGui::TextWrapped("density over height, bottom to top of the shell (%s)",
                     scene.clouds.profiles.empty() ? "classic" : scene.clouds.profiles.c_str());
  for (size_t i = 0; i < plotted.table.genera.size(); ++i) {
    const CloudGenus& g = plotted.table.genera[i];
    const std::string label = g.name + " (" + std::to_string(g.type).substr(0, 4) + ")";
    ImGui::PlotLines(label.c_str(), plotted.density[i].data(), k_plot_points, 0, nullptr, 0.0f,
                     1.0f, ImVec2(0, ImGui::GetFontSize() * 2.5f));
  }
}

}  // namespace nimbus
