// Presentation: the finished frame blitted into a swapchain image.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

// Blits the finished frame (tonemapped RGBA8) into the swapchain image for presentation.
inline void add_present_pass(RenderGraph& graph, ImageHandle frame, ImageHandle swapchain_image) {
  const ImageDesc src = graph.resource(frame.index).image;
  const ImageDesc dst = graph.resource(swapchain_image.index).image;
  graph.add_pass("present blit")
      .transfer_src(frame)
      .transfer_dst(swapchain_image)
      .execute([=](PassContext& ctx) {
        // A blit converts RGBA to the swapchain's BGRA and scales if the sizes ever differ.
        VkImageBlit region{};
        region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.srcOffsets[1] = {int32_t(src.width), int32_t(src.height), 1};
        region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.dstOffsets[1] = {int32_t(dst.width), int32_t(dst.height), 1};
        vkCmdBlitImage(ctx.cmd(), ctx.image(frame).image(), access_info(Access::TransferSrc).layout,
                       ctx.image(swapchain_image).image(), access_info(Access::TransferDst).layout,
                       1, &region, VK_FILTER_NEAREST);
      });
}

}  // namespace nimbus
