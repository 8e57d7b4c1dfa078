#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

ImageHandle add_blur_pass(RenderGraph& graph, PipelineCache& pipelines, ImageHandle source) {
  const ImageDesc desc = graph.resource(source.index).image;
  ImageHandle out = graph.create_image(graph.resource(source.index).name + " blurred", desc);
  const ComputePipeline& pipeline = pipelines.get(
      "blur", {{BindingType::SampledImage, BindingType::StorageImage}, sizeof(gpu::BlurParams)});
  graph.add_pass("blur").sampled_read(source).storage_write(out).execute(
      [=, &pipeline](PassContext& ctx) {
        gpu::BlurParams p{desc.width, desc.height};
        ctx.dispatch(pipeline, {Bind::sampled(source), Bind::storage(out)}, p,
                     PassContext::groups(desc.width, NIMBUS_TILE),
                     PassContext::groups(desc.height, NIMBUS_TILE));
      });
  return out;
}

}  // namespace nimbus
