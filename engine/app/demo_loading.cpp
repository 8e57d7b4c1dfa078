// Scenes the demo loads while it runs: presets and dropped files.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "app/demo_state.h"
#include "io/image_writer.h"

namespace nimbus {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

void load_preset(DemoState& state, const std::string& name) {
  try {
    *state.live = embedded_scene(name);
    state.scene_name = name;
    const std::vector<std::string> names = embedded_scene_names();
    state.preset = int(std::find(names.begin(), names.end(), name) - names.begin());
    state.time_of_day.drive_sun = false;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
  }
}

void load_dropped_file(DemoState& state, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png" || ext == ".exr") {  // a weather map: tried when the graph is rebuilt
    state.live->weather.image = std::filesystem::absolute(path).string();
    std::fprintf(stderr, "nimbus: weather map %s\n", path.c_str());
    return;
  }
  try {
    *state.live = load_scene(path);
    state.scene_name = std::filesystem::path(path).stem().string();
    state.preset = -1;
    state.time_of_day.drive_sun = false;
    std::fprintf(stderr, "nimbus: loaded %s\n", path.c_str());
  } catch (const SceneError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
  }
}

}  // namespace nimbus
