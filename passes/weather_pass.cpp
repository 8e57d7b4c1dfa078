#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

void add_weather_pass(RenderGraph& graph, ImageHandle weather, const gpu::WeatherParams& params) {
  graph.add_pass("weather map")
      .shader("weather")
      .push<gpu::WeatherParams>()
      .storage_write(weather)
      .run_once()
      .execute([=](PassContext& ctx) {
        ctx.dispatch(params, PassContext::groups(params.size, NIMBUS_TILE),
                     PassContext::groups(params.size, NIMBUS_TILE));
      });
}

}  // namespace nimbus
