#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

void add_weather_pass(RenderGraph& graph, PipelineCache& pipelines, ImageHandle weather,
                      const gpu::WeatherParams& params) {
  const ComputePipeline& pipeline =
      pipelines.get("weather", {{BindingType::StorageImage}, sizeof(gpu::WeatherParams)});
  graph.add_pass("weather map")
      .storage_write(weather)
      .run_once()
      .execute([=, &pipeline](PassContext& ctx) {
        ctx.dispatch(pipeline, {Bind::storage(weather)}, params,
                     PassContext::groups(params.size, NIMBUS_TILE),
                     PassContext::groups(params.size, NIMBUS_TILE));
      });
}

}  // namespace nimbus
