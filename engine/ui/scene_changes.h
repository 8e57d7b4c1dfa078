// "Save as" for the demo: a scene file with only the keys that differ from the table's defaults
// (scene_defaults()), so a saved scene reads as what was changed, like the shipped ones.
#pragma once

#include <filesystem>
#include <string>

#include "io/scene.h"

namespace nimbus {

// The JSON of `scene`'s non-default keys (and its description), grouped as scene_to_json
// groups them. A relative weather.image, which `scene` resolves from scene.folder, is rewritten
// relative to `destination_folder`, where the file will be read from.
std::string scene_changes_json(const Scene& scene, const std::filesystem::path& destination_folder);

// Writes scene_changes_json to `path` atomically (io/atomic_file.h); throws IoError.
void save_scene_changes(const Scene& scene, const std::filesystem::path& path);

}  // namespace nimbus
