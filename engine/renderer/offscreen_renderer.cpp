#include "renderer/offscreen_renderer.h"

#include <nimbus_shaders.h>

#include <cstring>

#include "graph/gpu_graph.h"
#include "vk/commands.h"
#include "vk/context.h"

namespace nimbus {

RenderResult render_offscreen(const Context& context, const RenderRequest& request,
                              const ProgressFn& progress) {
  Allocator allocator(context);
  Samplers samplers(context);
  PipelineCache pipelines(context, &nimbus::shaders::spirv);
  CommandRunner commands(context);

  RenderGraph graph;
  FrameGraph frame = build_frame_graph(graph, pipelines, request.scene, request.width,
                                       request.height, request.output);
  VkDeviceSize bytes = graph.resource(frame.readback.index).buffer.size;
  Buffer readback(context, allocator, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                  MemoryUse::HostReadback, "readback");

  GpuGraph gpu(context, allocator, samplers, std::move(graph));
  gpu.bind_import(frame.readback, readback);
  gpu.build({.aliasing = request.aliasing});

  for (uint32_t f = 0; f < request.frames; ++f) {
    gpu.record(commands.begin(), f);
    commands.submit_and_wait();
    if (progress) progress(f + 1, request.frames);
  }

  RenderResult result;
  result.width = request.width;
  result.height = request.height;
  result.plan = describe(gpu.graph(), gpu.plan());
  if (request.output == FrameOutput::Hdr) {
    result.hdr.resize(bytes / 2);
    std::memcpy(result.hdr.data(), readback.mapped(), bytes);
  } else {
    result.ldr.resize(bytes);
    std::memcpy(result.ldr.data(), readback.mapped(), bytes);
  }
  return result;
}

}  // namespace nimbus
