// Texture transfers: uploading loaded textures, downloading baked ones.
// One pass a file, header only: the frame assembly (renderer/frame_graph.cpp) includes the file
// and calls it; docs/adding-a-pass.md walks through a new one.
#pragma once

#include "graph/gpu_graph.h"
#include "passes/passes.h"

namespace nimbus {

namespace texture_transfer_detail {
// One copy region per mip level, packed level 0 first.
inline std::vector<VkBufferImageCopy> mip_chain_regions(const ImageDesc& desc) {
  const uint32_t texel = format_bytes(desc.format);
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize offset = 0;
  for (uint32_t level = 0; level < desc.mip_levels; ++level) {
    VkExtent3D extent{std::max(desc.width >> level, 1u), std::max(desc.height >> level, 1u),
                      std::max(desc.depth >> level, 1u)};
    VkBufferImageCopy r{};
    r.bufferOffset = offset;
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    r.imageExtent = extent;
    regions.push_back(r);
    offset += VkDeviceSize(extent.width) * extent.height * extent.depth * texel;
  }
  return regions;
}
}  // namespace texture_transfer_detail

// Fills the persistent image `name` from `staging`, an imported buffer in the HostWrite state
// holding `contents` (every mip level, level 0 first: a loaded noise file or weather-map image),
// keyed by those bytes; returns the image. Pass name: "upload <name>".
inline ImageHandle add_upload_pass(RenderGraph& graph, const std::string& name,
                                   const ImageDesc& desc, std::span<const uint8_t> contents,
                                   BufferHandle staging) {
  ImageHandle image = graph.create_persistent_image(name, desc, content_key("upload", contents));
  graph.add_pass("upload " + name)
      .transfer_src(staging)
      .transfer_dst(image)
      .execute([=](PassContext& ctx) {
        std::vector<VkBufferImageCopy> regions = texture_transfer_detail::mip_chain_regions(desc);
        vkCmdCopyBufferToImage(ctx.cmd(), ctx.buffer(staging).buffer(), ctx.image(image).image(),
                               access_info(Access::TransferDst).layout,
                               static_cast<uint32_t>(regions.size()), regions.data());
      });
  return image;
}

// Copies every mip level of `image` into the imported host-visible `buffer` (saving noise).
inline void add_download_pass(RenderGraph& graph, const std::string& name, ImageHandle image,
                              BufferHandle buffer) {
  const ImageDesc desc = graph.resource(image.index).image;
  graph.mark_output(buffer, Access::HostRead);
  graph.add_pass(name).transfer_src(image).transfer_dst(buffer).execute([=](PassContext& ctx) {
    std::vector<VkBufferImageCopy> regions = texture_transfer_detail::mip_chain_regions(desc);
    vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(image).image(),
                           access_info(Access::TransferSrc).layout, ctx.buffer(buffer).buffer(),
                           static_cast<uint32_t>(regions.size()), regions.data());
  });
}

}  // namespace nimbus
