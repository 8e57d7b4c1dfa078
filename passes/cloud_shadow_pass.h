// The cloud shadow map (cloud_shadow.comp, shared/cloud_shadow.glsl): sunlight's transmittance
// through the cloud layer, top-down around the camera, per frame. The ground, the aerial
// perspective and the god rays read it.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <algorithm>

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Texels across the square map for a frame of width x height: it costs size^2 * 16 density
// samples, so it follows the frame (half its longer side), 64 to 160 across (texels of 500 m at
// the default 40 km half width). 256 across cost 16 ms of the 1280x720 frame against 7 ms, for
// a picture 57-66 dB from 160's (cumulus, sunset, toward-sun; the haze of distant clouds).
inline uint32_t cloud_shadow_size(uint32_t width, uint32_t height) {
  return std::clamp<uint32_t>(std::max(width, height) / 2, 64, 160);
}

inline ImageHandle add_cloud_shadow_pass(RenderGraph& graph, BufferHandle frame_params,
                                         const CloudTextureHandles& textures, uint32_t size) {
  const ImageDesc desc{.width = size, .height = size, .format = VK_FORMAT_R32_SFLOAT};
  ImageHandle map = graph.create_image("cloud shadow map", desc);
  graph.add_pass("cloud shadow map")
      .shader("cloud_shadow")
      .uniform_read(frame_params)
      .sampled_read(textures.base, SamplerKind::LinearRepeat)
      .sampled_read(textures.detail, SamplerKind::LinearRepeat)
      .sampled_read(textures.noise2d, SamplerKind::LinearRepeat)
      .sampled_read(textures.weather, SamplerKind::LinearRepeat)
      .storage_write(map)
      .sampled_read(textures.profiles)
      .execute([=](PassContext& ctx) {
        ctx.dispatch(PassContext::groups(size, NIMBUS_TILE),
                     PassContext::groups(size, NIMBUS_TILE));
      });
  return map;
}

}  // namespace nimbus
