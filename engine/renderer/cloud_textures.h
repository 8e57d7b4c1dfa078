// The cloud model's persistent textures in a frame's graph: the noise volumes (baked, or uploaded
// from the files `nimbus bake-noise` saves) and the weather map (generated from the scene's
// weather.* keys, or uploaded from the image the scene names). Each is a persistent image keyed
// by what it is made from, so a store that already holds it skips the pass that makes it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "io/scene.h"
#include "io/texture_files.h"
#include "passes/passes.h"
#include "renderer/host_buffers.h"

namespace nimbus {

// The three noise files of a folder, in CloudTextureHandles order.
const std::vector<std::string>& noise_file_names();

// Noise volumes loaded from a folder (every mip level, level 0 first); empty: bake them.
struct NoiseFiles {
  std::vector<std::vector<uint8_t>> volumes;  // base, detail, 2D
};
// Throws IoError naming the file when one is missing, truncated or of the wrong size.
NoiseFiles load_noise_files(const std::filesystem::path& dir);

// The noise volumes: baked, or uploaded from `files` through staging buffers in `buffers`.
CloudTextureHandles add_noise_textures(RenderGraph& graph, const NoiseFiles& files,
                                       HostBuffers& buffers);

// The noise volumes and the weather map: `painted` when given (the demo's weather-map painter),
// else the blend of the scene's weather_states at each frame's time (taken from `live` when set;
// renderer/weather_over_time.h), else the scene's weather image or the generated map. Throws
// IoError when a weather image of the scene cannot be read.
CloudTextureHandles add_cloud_textures(RenderGraph& graph, const Scene& scene,
                                       const NoiseFiles& files, HostBuffers& buffers,
                                       const Rgba8Image* painted = nullptr,
                                       std::shared_ptr<const Scene> live = nullptr);

}  // namespace nimbus
