// Weather over time in a frame's graph: a scene's weather_states as a persistent atlas (made once
// per scene) and the per-frame blend that turns the scene time into the weather map
// (io/weather_states.h is the schedule, passes/weather_states_pass.h the passes).
#pragma once

#include <memory>
#include <vector>

#include "graph/render_graph.h"
#include "io/scene.h"
#include "io/texture_files.h"
#include "renderer/host_buffers.h"

namespace nimbus {

// Texels a side of a generated weather map, and of every state when no state is an image.
constexpr uint32_t k_weather_size = 512;

// The images of the scene's image states, in state order (an empty image for a generated
// state). Throws IoError naming the file when one cannot be read, or when they are not all
// square and of one size (the atlas holds one size; generated states take it too).
std::vector<Rgba8Image> load_weather_state_images(const Scene& scene);

// The atlas of the scene's states and the blend pass; returns the frame's weather map. Each
// frame's scene time comes from `live` when set (the demo), else from `scene`, at that frame.
ImageHandle add_weather_over_time(RenderGraph& graph, const Scene& scene, HostBuffers& buffers,
                                  std::shared_ptr<const Scene> live);

}  // namespace nimbus
