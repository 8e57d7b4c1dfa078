// Host-visible buffers a graph imports: staging buffers that uploads copy from, and readback
// buffers that the host reads after a frame. Each is made together with its import, so the graph
// binds it by handle (bind), never by name.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "graph/render_graph.h"
#include "vk/resources.h"

namespace nimbus {

class Allocator;
class Context;
class GpuGraph;

class HostBuffers {
 public:
  HostBuffers(const Context& context, Allocator& allocator);
  // For planning (Renderer::check_limits): imports the buffers into the graph with their sizes
  // but allocates nothing; such a set cannot be bound or read.
  static HostBuffers planning_only() { return HostBuffers(); }

  // A buffer holding `bytes`, imported in the HostWrite state for a pass to copy from.
  BufferHandle upload(RenderGraph& graph, const std::string& name, std::span<const uint8_t> bytes);
  // A buffer of `size` bytes for a pass to copy results into (add_readback_pass marks it an
  // output, host-readable at the end of every frame).
  BufferHandle readback(RenderGraph& graph, const std::string& name, VkDeviceSize size);

  const Buffer& operator[](BufferHandle handle) const;
  // Binds every buffer to its import in `gpu`, which was built from the graph they were made in.
  void bind(GpuGraph& gpu) const;

 private:
  HostBuffers() = default;
  BufferHandle add(RenderGraph& graph, const std::string& name, VkDeviceSize size,
                   VkBufferUsageFlags usage, MemoryUse use, std::optional<Access> state);
  const Context* context_ = nullptr;  // null: planning only
  Allocator* allocator_ = nullptr;
  std::vector<std::pair<BufferHandle, std::unique_ptr<Buffer>>> buffers_;
};

}  // namespace nimbus
