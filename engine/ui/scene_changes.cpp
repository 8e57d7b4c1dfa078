#include "ui/scene_changes.h"

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace nimbus {
namespace {

// Removes from `doc` every leaf equal in `defaults`, and the objects left empty.
void prune(nlohmann::ordered_json& doc, const nlohmann::ordered_json& defaults) {
  for (auto it = doc.begin(); it != doc.end();) {
    const auto other = defaults.find(it.key());
    if (other != defaults.end() && it->is_object()) prune(*it, *other);
    const bool same = other != defaults.end() && (it->is_object() ? it->empty() : *it == *other);
    it = same ? doc.erase(it) : std::next(it);
  }
}

}  // namespace

std::string scene_changes_json(const Scene& scene,
                               const std::filesystem::path& destination_folder) {
  Scene copy = scene;
  // A relative image path (the weather image, each weather state's) is rebased on the new folder.
  auto rebase = [&](std::string& path) {
    std::filesystem::path image = path;
    if (image.empty() || !image.is_relative()) return;
    std::error_code ec;
    const std::filesystem::path from = std::filesystem::absolute(scene.folder / image, ec);
    const std::filesystem::path to = std::filesystem::absolute(destination_folder, ec);
    std::filesystem::path rebased = from.lexically_normal().lexically_relative(to);
    path = (rebased.empty() ? from : rebased).generic_string();
  };
  rebase(copy.weather.image);
  for (WeatherState& state : copy.weather_states) rebase(state.weather.image);
  auto doc = nlohmann::ordered_json::parse(scene_to_json(copy));
  prune(doc, nlohmann::ordered_json::parse(scene_to_json(scene_defaults())));
  return doc.dump(2) + "\n";
}

void save_scene_changes(const Scene& scene, const std::filesystem::path& path) {
  const std::string text = scene_changes_json(scene, path.parent_path());
  write_file_atomically(path, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

}  // namespace nimbus
