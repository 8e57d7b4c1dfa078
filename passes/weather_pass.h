// The generated weather map (coverage, precipitation, type).
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// The pass `name` that generates one weather map from tiling noise into `target` (rows
// params.row to params.row + params.size: a map of its own, or one state's band of the weather
// states' atlas).
inline void add_weather_generate_pass(RenderGraph& graph, const std::string& name,
                                      ImageHandle target, const gpu::WeatherParams& params) {
  graph.add_pass(name).shader("weather").push<gpu::WeatherParams>().storage_write(target).execute(
      [=](PassContext& ctx) {
        ctx.dispatch(params, PassContext::groups(params.size, NIMBUS_TILE),
                     PassContext::groups(params.size, NIMBUS_TILE));
      });
}

// Generates the weather map (persistent "weather map", params.size square, keyed by `params`)
// from tiling noise; returns it.
inline ImageHandle add_weather_pass(RenderGraph& graph, const gpu::WeatherParams& params) {
  // The pass reads nothing but its push constants, so they are the key.
  ImageHandle weather = graph.create_persistent_image(
      "weather map",
      {.width = params.size, .height = params.size, .format = VK_FORMAT_R8G8B8A8_UNORM},
      params_key("weather map", params));
  add_weather_generate_pass(graph, "weather map", weather, params);
  return weather;
}

}  // namespace nimbus
