#include "renderer/frame_graph.h"

#include "renderer/frame_params.h"

namespace nimbus {

FrameGraph build_frame_graph(RenderGraph& graph, PipelineCache& pipelines,
                             const FrameSettings& settings, const CloudTextureHandles& textures) {
  const uint32_t w = settings.width, h = settings.height;
  FrameGraph frame;
  BufferHandle params = add_frame_params_pass(graph, [settings](uint64_t f) {
    return make_frame_params(settings.scene, settings.width, settings.height, f,
                             settings.debug_view);
  });
  frame.counters = graph.create_buffer("cloud counters", {sizeof(gpu::CloudCounters)});
  add_clear_counters_pass(graph, frame.counters);
  ImageHandle sky = add_sky_pass(graph, pipelines, params, textures, w, h);
  CloudTraceOutputs clouds =
      add_cloud_trace_pass(graph, pipelines, params, textures, frame.counters, w, h);
  ImageHandle composite =
      add_composite_pass(graph, pipelines, sky, clouds, textures, settings.debug_view);
  frame.hdr = add_accumulate_pass(graph, pipelines, composite);
  frame.ldr = add_tonemap_pass(graph, pipelines, frame.hdr, settings.scene.tonemap.exposure,
                               settings.debug_view != NIMBUS_VIEW_NONE);
  return frame;
}

}  // namespace nimbus
