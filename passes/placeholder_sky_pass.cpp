#include "graph/gpu_graph.h"
#include "passes/halton.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_placeholder_sky_pass(RenderGraph& graph, PipelineCache& pipelines,
                                     const gpu::SkyParams& params) {
  ImageHandle out = graph.create_image(
      "sky hdr",
      {.width = params.width, .height = params.height, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  const ComputePipeline& pipeline =
      pipelines.get("placeholder_sky", {{BindingType::StorageImage}, sizeof(gpu::SkyParams)});
  graph.add_pass("placeholder sky").storage_write(out).execute([=, &pipeline](PassContext& ctx) {
    gpu::SkyParams p = params;
    // Frame 0 samples pixel centres; later frames spread over the pixel (index 1.. of Halton).
    uint32_t i = static_cast<uint32_t>(ctx.frame() % 64);
    p.jitter = i == 0 ? glm::vec2(0.0f) : glm::vec2(halton(i, 2) - 0.5f, halton(i, 3) - 0.5f);
    ctx.dispatch(pipeline, {Bind::storage(out)}, p, PassContext::groups(p.width, NIMBUS_TILE),
                 PassContext::groups(p.height, NIMBUS_TILE));
  });
  return out;
}

}  // namespace nimbus
