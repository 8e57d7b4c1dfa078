#include "renderer/host_buffers.h"

#include <cstring>
#include <stdexcept>

#include "graph/gpu_graph.h"

namespace nimbus {

HostBuffers::HostBuffers(const Context& context, Allocator& allocator)
    : context_(&context), allocator_(&allocator) {}

BufferHandle HostBuffers::add(RenderGraph& graph, const std::string& name, VkDeviceSize size,
                              VkBufferUsageFlags usage, MemoryUse use,
                              std::optional<Access> state) {
  BufferHandle h = graph.import_buffer(name, {size}, state);
  if (!context_) return h;
  buffers_.emplace_back(h,
                        std::make_unique<Buffer>(*context_, *allocator_, size, usage, use, name));
  return h;
}

BufferHandle HostBuffers::upload(RenderGraph& graph, const std::string& name,
                                 std::span<const uint8_t> bytes) {
  BufferHandle h = add(graph, name, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       MemoryUse::HostUpload, Access::HostWrite);
  if (context_) std::memcpy(buffers_.back().second->mapped(), bytes.data(), bytes.size());
  return h;
}

BufferHandle HostBuffers::readback(RenderGraph& graph, const std::string& name, VkDeviceSize size) {
  return add(graph, name, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::HostReadback,
             std::nullopt);
}

const Buffer& HostBuffers::operator[](BufferHandle handle) const {
  for (const auto& [h, buffer] : buffers_)
    if (h == handle) return *buffer;
  throw std::logic_error("HostBuffers: buffer " + std::to_string(handle.index) + " is not mine");
}

void HostBuffers::bind(GpuGraph& gpu) const {
  for (const auto& [h, buffer] : buffers_) gpu.bind_import(h, *buffer);
}

}  // namespace nimbus
