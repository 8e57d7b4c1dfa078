// Runs small graphs of real Nimbus passes on tiny synthetic inputs (validation on): float images
// uploaded from the host, results read back after the last frame. For property tests of one
// pass at a time, independent of the golden images.
#pragma once

#include <nimbus_shaders.h>

#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "gpu_test_support.h"
#include "graph/gpu_graph.h"
#include "graph/persistent_store.h"
#include "passes/readback_pass.h"
#include "vk/commands.h"

namespace nimbus::testing {

class PassRig {
 public:
  const Context& context = validated_context();
  Allocator allocator{context};
  Samplers samplers{context};
  PipelineCache pipelines{context, &nimbus::shaders::spirv, &nimbus::shaders::reflection};
  CommandRunner commands{context};
  PersistentStore store{context, allocator};  // for passes that make persistent images

  // A w x h RGBA32F image holding `rgba` (4 floats a texel), copied in every frame from a host
  // buffer that rewrite() may change between frames.
  ImageHandle input(RenderGraph& graph, const std::string& name, uint32_t w, uint32_t h,
                    const std::vector<float>& rgba) {
    const VkDeviceSize bytes = rgba.size() * sizeof(float);
    auto& staging = buffers_.emplace_back(
        std::make_unique<Buffer>(context, allocator, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                 MemoryUse::HostUpload, name + " staging"));
    std::memcpy(staging->mapped(), rgba.data(), bytes);
    inputs_.emplace_back(ImageHandle{}, staging.get());
    BufferHandle src = graph.import_buffer(name + " staging", {bytes}, Access::HostWrite);
    handles_.push_back(src);
    ImageHandle image = graph.create_image(
        name, {.width = w, .height = h, .format = VK_FORMAT_R32G32B32A32_SFLOAT});
    graph.add_pass("upload " + name)
        .transfer_src(src)
        .transfer_dst(image)
        .execute([=](PassContext& ctx) {
          VkBufferImageCopy region{};
          region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
          region.imageExtent = {w, h, 1};
          vkCmdCopyBufferToImage(ctx.cmd(), ctx.buffer(src).buffer(), ctx.image(image).image(),
                                 access_info(Access::TransferDst).layout, 1, &region);
        });
    inputs_.back().first = image;
    return image;
  }

  // New contents for an input, for the frames after this call (between frames only).
  void rewrite(ImageHandle image, const std::vector<float>& rgba) {
    for (auto& [handle, buffer] : inputs_)
      if (handle == image) std::memcpy(buffer->mapped(), rgba.data(), rgba.size() * sizeof(float));
  }

  // Reads `image` (level 0) back after every frame; returns the index for result().
  size_t read_back(RenderGraph& graph, ImageHandle image) {
    const ImageDesc& d = graph.resource(image.index).image;
    const VkDeviceSize bytes = VkDeviceSize(d.width) * d.height * d.depth * format_bytes(d.format);
    buffers_.push_back(std::make_unique<Buffer>(context, allocator, bytes,
                                                VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                MemoryUse::HostReadback, "readback"));
    BufferHandle h = graph.import_buffer("readback " + graph.resource(image.index).name, {bytes});
    handles_.push_back(h);
    add_readback_pass(graph, image, h);
    readbacks_.push_back({buffers_.size() - 1, bytes});
    return readbacks_.size() - 1;
  }

  // Builds and runs `frames` frames; `after_frame` sees each frame's results.
  void run(RenderGraph graph, uint32_t frames, std::function<void(GpuGraph&)> bind = {},
           std::function<void(uint32_t)> after_frame = {}) {
    GpuGraph gpu(context, allocator, samplers, pipelines, std::move(graph), &store);
    for (size_t i = 0; i < handles_.size(); ++i) gpu.bind_import(handles_[i], *buffers_[i]);
    if (bind) bind(gpu);
    gpu.build();
    for (uint32_t f = 0; f < frames; ++f) {
      gpu.record(commands.begin(), f);
      commands.submit_and_wait();
      if (after_frame) after_frame(f);
    }
  }

  template <typename T>
  std::vector<T> result(size_t readback) const {
    const auto& [buffer, bytes] = readbacks_.at(readback);
    std::vector<T> out(bytes / sizeof(T));
    std::memcpy(out.data(), buffers_[buffer]->mapped(), bytes);
    return out;
  }

 private:
  std::vector<std::unique_ptr<Buffer>> buffers_;  // imported, in the order of handles_
  std::vector<BufferHandle> handles_;
  std::vector<std::pair<size_t, VkDeviceSize>> readbacks_;
  std::vector<std::pair<ImageHandle, Buffer*>> inputs_;
};

}  // namespace nimbus::testing
