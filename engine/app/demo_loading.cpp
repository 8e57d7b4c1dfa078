// Scenes the demo loads while it runs: presets and dropped files.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "app/demo_state.h"
#include "io/image_writer.h"
#include "ui/scene_changes.h"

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
    state.painter.discard();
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
    state.painter.discard();
    std::fprintf(stderr, "nimbus: weather map %s\n", path.c_str());
    return;
  }
  try {
    *state.live = load_scene(path);
    state.painter.discard();
    state.scene_name = std::filesystem::path(path).stem().string();
    state.preset = -1;
    state.time_of_day.drive_sun = false;
    std::fprintf(stderr, "nimbus: loaded %s\n", path.c_str());
  } catch (const SceneError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
  }
}

void save_scene_as(const DemoState& state, const std::string& path) {
  try {
    save_scene_changes(*state.live, path);
    std::fprintf(stderr, "saved %s\n", path.c_str());
  } catch (const IoError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
  }
}

void save_painted_weather(DemoState& state, const std::string& path) {
  const Rgba8Image& map = state.painter.canvas.map();
  if (!state.painter.canvas.loaded()) {
    std::fprintf(stderr, "nimbus: the painter has no weather map yet\n");
    return;
  }
  try {
    check_output_path(path);
    write_png(path, map.width, map.height, map.pixels);
    // Relative to where the scene resolves its paths from, as a scene file would write it.
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path from = fs::absolute(state.live->folder.empty() ? "." : state.live->folder, ec);
    const fs::path rel = fs::absolute(path, ec).lexically_normal().lexically_relative(from);
    state.live->weather.image = rel.empty() ? fs::absolute(path).string() : rel.generic_string();
    std::fprintf(stderr, "saved %s\n", path.c_str());
  } catch (const IoError& e) {
    std::fprintf(stderr, "nimbus: %s\n", e.what());
  }
}

}  // namespace nimbus
