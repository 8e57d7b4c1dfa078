// The light volume (light_volume.comp): the trace's light cone baked per frame into a
// low-resolution box over the cloud layer around the camera (optimise.light_volume).
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <algorithm>

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Texels of the light volume (x and z across the box, y up the shell) for a frame of
// width x height. Its cost is size^2 * layers cone evaluations, so it follows the frame: about
// one column per 4x4 traced-ray block of the frame's longer side, 40 to 192 across.
struct LightVolumeSize {
  uint32_t across, layers;
};
inline LightVolumeSize light_volume_size(uint32_t width, uint32_t height) {
  const uint32_t across = std::clamp<uint32_t>(std::max(width, height) / 12, 32, 160);
  return {across, 16};
}

// The pass's name: `nimbus bench` times it with the trace, as both add to the work counters.
inline constexpr const char* k_light_volume_pass = "light volume";

// Writes the light volume and adds the cones it evaluated to `counters` (cleared before).
// `fetch_twice`: `nimbus bench`'s pricing of the counted fetches (FrameSettings.fetch_twice).
inline ImageHandle add_light_volume_pass(RenderGraph& graph, BufferHandle frame_params,
                                         const CloudTextureHandles& textures, BufferHandle counters,
                                         LightVolumeSize size, bool fetch_twice = false) {
  const ImageDesc desc{.width = size.across,
                       .height = size.layers,
                       .depth = size.across,
                       .format = VK_FORMAT_R32_SFLOAT};
  ImageHandle volume = graph.create_image("light volume", desc);
  graph.add_pass(k_light_volume_pass)
      .shader("light_volume")
      .specialise(0, fetch_twice ? 1u : 0u)  // k_fetch_twice
      .uniform_read(frame_params)
      .sampled_read(textures.base, SamplerKind::LinearRepeat)
      .sampled_read(textures.detail, SamplerKind::LinearRepeat)
      .sampled_read(textures.noise2d, SamplerKind::LinearRepeat)
      .sampled_read(textures.weather, SamplerKind::LinearRepeat)
      .storage_write(volume)
      .storage_read_write(counters)
      .sampled_read(textures.profiles)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(PassContext::groups(desc.width, NIMBUS_VOLUME_GROUP_X),
                     PassContext::groups(desc.height, NIMBUS_VOLUME_GROUP_Y),
                     PassContext::groups(desc.depth, NIMBUS_VOLUME_GROUP_Z));
      });
  return volume;
}

}  // namespace nimbus
