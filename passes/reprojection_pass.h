// Reprojection: full-resolution clouds from the quarter-resolution trace and history.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include <memory>

#include "graph/gpu_graph.h"
#include "passes/cloud_trace_pass.h"
#include "passes/frame_rows.h"

namespace nimbus {

// Full-resolution clouds from the quarter-resolution trace and last frame's result, which it
// keeps as a history image and returns. `block` must be the trace's (f.temporal.trace_scale);
// `lightning`: the scene's lightning.enabled. Both are specialisation constants of the shader
// (reproject.comp says why), so the pipeline holds only the code the scene can reach.
// With `rows` (the frame's split rows, frame_rows.h) the rows where no ray meets the cloud layer
// (below the horizon of a camera under it: a third or more of the default frame) are cleared by a
// pipeline without the reprojection ("reprojection clear"), from the first cloudless row, two cells
// for the 3x3 around it and the rest of the tile on. Those rows are 0, as this frame's samples
// there; the full pass would have kept a resampled history there (within 0.002 of 0 where the view
// moves, unclipped where it stands still), so a view tilting slowly no longer smears the horizon's
// clouds down into them.
inline ImageHandle add_reprojection_pass(RenderGraph& graph, BufferHandle frame_params,
                                         const CloudTraceOutputs& trace, uint32_t width,
                                         uint32_t height, uint32_t block = 2,
                                         bool lightning = false,
                                         std::shared_ptr<const FrameRows> rows = nullptr) {
  ImageHandle history = graph.create_history_image(
      "clouds (reprojected)",
      {.width = width, .height = height, .format = VK_FORMAT_R16G16B16A16_SFLOAT});
  // A pixel reads the cells of the 3x3 around its own: the reprojection takes two cells (2 x
  // block rows) more, to the next whole tile.
  auto split = [block](const FrameRows& r) {
    return whole_tiles(r.first_cloudless_row + 2 * block + NIMBUS_TILE - 1);
  };
  add_row_passes(graph,
                 {"reprojection", "reprojection clear", width, height, NIMBUS_TILE, NIMBUS_TILE},
                 rows, split, [&](PassBuilder& pass, RowPart part) {
                   pass.shader("reproject")
                       .specialise(0, block)
                       .specialise(1, lightning ? 1u : 0u)
                       .specialise(2, part == RowPart::Beyond ? 1u : 0u)  // k_clear
                       .push<gpu::DispatchRows>()
                       .uniform_read(frame_params)
                       .sampled_read(trace.clouds)
                       .sampled_read(trace.depth)
                       .history_read(history);
                   write_rows(pass, history, part);
                 });
  return history;
}

}  // namespace nimbus
