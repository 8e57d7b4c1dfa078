// The fetch-rate probes (fetch_probe.comp, fetch_probe_2d.comp): how many trilinear 3D fetches
// per second the device does from a volume like the base noise, against which `nimbus bench`
// puts the cloud pass's achieved fetch rate, and how many bilinear 2D fetches from a texture like
// the curl map, which price the pass's 2D fetches. Not part of any frame: bench builds a graph of
// its own for it. One pass a file, header only; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <cmath>
#include <string>

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Fetches each probe invocation makes: about as many as a cloud ray's march (36-96 steps).
constexpr uint32_t k_fetch_probe_fetches = 64;

// The probe's access pattern over a volume of `volume_texels` a side, `width` x `height`
// invocations. Coherent walks step 0.7 texel per fetch and lie 0.25 texel apart: with the
// default scene as it was when the walk was chosen (48-128 steps; 36-96 now, ~105 m, ~1 texel a
// step), a 40-degree ray crosses the 3 km layer (4.7 km) in about 60 steps of 80 m, a
// base-noise texel is 14 km / 128 = 109 m, and neighbouring pixels' rays at 320x180 (0.33
// degrees apart) are about 30 m apart 5 km out. Random: every fetch anywhere in the tile.
// `lod`: the mip level read (the light cone reads levels 0 to 3). `dz` 0: the 2D probe's walk,
// the same in the plane.
inline gpu::FetchProbeParams fetch_probe_params(uint32_t width, uint32_t height, bool random,
                                                uint32_t volume_texels, float lod = 0.0f,
                                                float dz = 0.74f) {
  const float texel = 1.0f / float(volume_texels);
  const float dx = 0.3f, dy = 0.6f;  // with dz, a direction up and across the volume
  const float norm = 0.7f * texel / std::sqrt(dx * dx + dy * dy + dz * dz);
  gpu::FetchProbeParams p{};
  p.step = {dx * norm, dy * norm, dz * norm, 0.0f};
  p.spacing = {0.25f * texel, 0.25f * texel};
  p.width = width;
  p.height = height;
  p.fetches = k_fetch_probe_fetches;
  p.random = random ? 1u : 0u;
  p.lod = lod;
  return p;
}

// The 2D probe's walks over a texture of `texels` a side: the 3D walks' spacing and step length
// in texels, in the plane (the march's weather and curl lookups move about as far per step).
inline gpu::FetchProbeParams fetch_probe_2d_params(uint32_t width, uint32_t height,
                                                   uint32_t texels) {
  return fetch_probe_params(width, height, false, texels, 0.0f, 0.0f);
}

// The probe pass `name` over `texture` (sampled with linear filtering, repeating, as the cloud
// pass samples the noise and the maps): fetch_probe.comp for a volume, fetch_probe_2d.comp for a
// 2D texture. Its per-invocation sums go into a buffer kept as an output, so nothing culls or
// drops the fetches.
inline BufferHandle add_fetch_probe_pass(RenderGraph& graph, const std::string& name,
                                         ImageHandle texture, const gpu::FetchProbeParams& p) {
  BufferHandle sums =
      graph.create_buffer(name + " sums", {VkDeviceSize(p.width) * p.height * sizeof(float)});
  graph.mark_output(sums);
  graph.add_pass(name)
      .shader(graph.resource(texture.index).image.is_3d() ? "fetch_probe" : "fetch_probe_2d")
      .push<gpu::FetchProbeParams>()
      .sampled_read(texture, SamplerKind::LinearRepeat)  // binding 0
      .storage_write(sums)                               // binding 1
      .execute([=](PassContext& ctx) {
        ctx.dispatch(p, PassContext::groups(p.width, NIMBUS_TILE),
                     PassContext::groups(p.height, NIMBUS_TILE));
      });
  return sums;
}

}  // namespace nimbus
