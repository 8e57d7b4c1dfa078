// The cloud march (clouds.comp) and the clearing of its work counters.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <memory>
#include <optional>

#include "graph/gpu_graph.h"
#include "passes/frame_rows.h"
#include "passes/passes.h"

namespace nimbus {

struct CloudTraceOutputs {
  ImageHandle clouds;  // rgb in-scattered light, a = 1 - transmittance
  ImageHandle depth;   // transmittance-weighted cloud distance (m), 0 where clear
  ImageHandle debug;   // density, transmittance, steps, light optical depth
};

inline void add_clear_counters_pass(RenderGraph& graph, BufferHandle counters) {
  graph.add_pass("clear counters").transfer_dst(counters).execute([=](PassContext& ctx) {
    vkCmdFillBuffer(ctx.cmd(), ctx.buffer(counters).buffer(), 0, VK_WHOLE_SIZE, 0);
  });
}

// The cloud march at width x height, or (block 2 or 4: temporal.block) one pixel of every
// block x block square into images 1/block the width and height; adds its work to `counters`
// (see add_clear_counters_pass). Given `light_volume` (optimise.light_volume,
// light_volume_pass.h) it reads the light cone from it instead of sampling the cone per step.
// The atmosphere lights and fades the clouds: sunlight from the transmittance LUT, sky light
// from the sky irradiance, the aerial perspective froxels.
struct CloudAtmosphere {
  ImageHandle transmittance;  // atmosphere_luts_pass.h
  ImageHandle irradiance;     // sky_irradiance_pass.h
  ImageHandle aerial;         // aerial_perspective_pass.h
};
// What the trace's pipeline is specialised for (cloud_trace.glsl's constants 0-3 and 5), fixed for
// the graph's lifetime: code the scene cannot reach is left out of the pipeline.
struct CloudTraceSwitches {
  uint32_t flags = 0;       // NIMBUS_OPT_* bits of the scene (switch_flags, frame_params.h)
  bool lightning = false;   // lightning.enabled: flashes can light the clouds
  bool profiles = false;    // clouds.profiles names a table (the profile LUT is sampled)
  bool flat_bases = false;  // tests: without the base-darkening term (the reference's tests)
  bool fetch_twice = false;  // `nimbus bench`: every counted fetch twice (FrameSettings)
};
// The start of both trace passes' names ("cloud trace (quarter)", "cloud trace clear
// (quarter)"): `nimbus bench` times the passes that start with it.
inline constexpr const char* k_cloud_trace_pass = "cloud trace";

inline CloudTraceOutputs add_cloud_trace_pass(
    RenderGraph& graph, BufferHandle frame_params, const CloudTextureHandles& textures,
    BufferHandle counters, std::optional<ImageHandle> light_volume,
    const CloudAtmosphere& atmosphere, uint32_t width, uint32_t height, uint32_t block,
    const CloudTraceSwitches& switches, std::shared_ptr<const FrameRows> rows = nullptr) {
  const uint32_t w = (width + block - 1) / block, h = (height + block - 1) / block;
  const ImageDesc desc{.width = w, .height = h, .format = VK_FORMAT_R16G16B16A16_SFLOAT};
  const std::string suffix = block == 1 ? "" : block == 2 ? " (quarter)" : " (1/16)";
  CloudTraceOutputs out{
      graph.create_image("clouds" + suffix, desc),
      graph.create_image("cloud depth" + suffix,
                         {.width = w, .height = h, .format = VK_FORMAT_R32_SFLOAT}),
      graph.create_image("cloud debug" + suffix, desc)};
  // Cell row c traces pixel row c * block + (0 .. block - 1): from the first cell row at or past
  // the first cloudless pixel row, rounded up to the workgroup's rows, nothing is marched.
  auto split = [block](const FrameRows& r) {
    const uint32_t cells = PassContext::groups(r.first_cloudless_row, block);
    return PassContext::groups(cells, NIMBUS_TRACE_GROUP_Y) * NIMBUS_TRACE_GROUP_Y;
  };
  add_row_passes(graph,
                 {k_cloud_trace_pass + suffix, k_cloud_trace_pass + (" clear" + suffix), w, h,
                  NIMBUS_TRACE_GROUP_X, NIMBUS_TRACE_GROUP_Y},
                 rows, split, [&](PassBuilder& pass, RowPart part) {
                   pass.shader(light_volume ? "clouds_light_volume" : "clouds")
                       .specialise(0, switches.flags)
                       .specialise(1, switches.lightning ? 1u : 0u)
                       .specialise(2, switches.profiles ? 1u : 0u)
                       .specialise(3, switches.flat_bases ? 1u : 0u)
                       .specialise(4, part == RowPart::Beyond ? 1u : 0u)  // k_clear
                       .specialise(5, switches.fetch_twice ? 1u : 0u)
                       .push<gpu::DispatchRows>()
                       .uniform_read(frame_params)
                       .sampled_read(textures.base, SamplerKind::LinearRepeat)
                       .sampled_read(textures.detail, SamplerKind::LinearRepeat)
                       .sampled_read(textures.noise2d, SamplerKind::LinearRepeat)
                       .sampled_read(textures.weather, SamplerKind::LinearRepeat);
                   write_rows(pass, out.clouds, part);
                   write_rows(pass, out.debug, part).storage_read_write(counters);
                   write_rows(pass, out.depth, part);
                   if (light_volume)
                     pass.sampled_read(*light_volume);  // LinearClamp: the faces extend out
                   pass.sampled_read(atmosphere.transmittance)
                       .sampled_read(atmosphere.irradiance)
                       .sampled_read(atmosphere.aerial)
                       .sampled_read(textures.profiles);
                 });
  return out;
}

}  // namespace nimbus
