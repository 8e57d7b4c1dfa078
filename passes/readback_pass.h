// Readbacks: an image or buffer copied into host-visible memory after the frame.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Copies `image` (level 0) or `source` buffer into the imported host-visible `buffer` and marks
// the buffer as the frame's output, read by the host after the frame.
// `wanted`, when given, is asked at record time: the copy is skipped on frames it says no (the
// demo's screenshots), while the graph's barriers around the pass stay as planned.
inline void add_readback_pass(RenderGraph& graph, ImageHandle image, BufferHandle buffer,
                              std::function<bool()> wanted = {}) {
  const ImageDesc desc = graph.resource(image.index).image;
  graph.mark_output(buffer, Access::HostRead);
  graph.add_pass("readback " + graph.resource(image.index).name)
      .transfer_src(image)
      .transfer_dst(buffer)
      .execute([=](PassContext& ctx) {
        if (wanted && !wanted()) return;
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {desc.width, desc.height, desc.depth};
        vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(image).image(),
                               access_info(Access::TransferSrc).layout, ctx.buffer(buffer).buffer(),
                               1, &region);
      });
}

inline void add_buffer_readback_pass(RenderGraph& graph, BufferHandle source, BufferHandle buffer) {
  const VkDeviceSize size = graph.resource(source.index).buffer.size;
  graph.mark_output(buffer, Access::HostRead);
  graph.add_pass("readback " + graph.resource(source.index).name)
      .transfer_src(source)
      .transfer_dst(buffer)
      .execute([=](PassContext& ctx) {
        VkBufferCopy region{0, 0, size};
        vkCmdCopyBuffer(ctx.cmd(), ctx.buffer(source).buffer(), ctx.buffer(buffer).buffer(), 1,
                        &region);
      });
}

}  // namespace nimbus
