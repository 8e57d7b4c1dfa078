#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

void add_readback_pass(RenderGraph& graph, ImageHandle image, BufferHandle buffer) {
  const ImageDesc desc = graph.resource(image.index).image;
  graph.mark_output(buffer, Access::HostRead);
  graph.add_pass("readback " + graph.resource(image.index).name)
      .transfer_src(image)
      .transfer_dst(buffer)
      .execute([=](PassContext& ctx) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {desc.width, desc.height, desc.depth};
        vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(image).image(),
                               access_info(Access::TransferSrc).layout, ctx.buffer(buffer).buffer(),
                               1, &region);
      });
}

}  // namespace nimbus
