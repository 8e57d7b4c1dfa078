#include "renderer/frame_limits.h"

#include <algorithm>
#include <cstdio>

#include "graph/access.h"
#include "shared/gpu_params.h"
#include "vk/context.h"
#include "vk/resources.h"

namespace nimbus {

namespace {

// The heap of the first memory type with `flags`, as the allocator picks types (vk/allocator).
int heap_with(const VkPhysicalDeviceMemoryProperties& memory, VkMemoryPropertyFlags flags) {
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
    if ((memory.memoryTypes[i].propertyFlags & flags) == flags)
      return static_cast<int>(memory.memoryTypes[i].heapIndex);
  return -1;
}

std::string extent_text(const ImageDesc& d) {
  return std::to_string(d.width) + "x" + std::to_string(d.height) +
         (d.is_3d() ? "x" + std::to_string(d.depth) : "");
}

}  // namespace

std::string limit_bytes_text(VkDeviceSize bytes) {
  char buf[64];
  if (bytes >= (VkDeviceSize(1) << 30))
    std::snprintf(buf, sizeof buf, "%.2f GiB", double(bytes) / double(1 << 30));
  else
    std::snprintf(buf, sizeof buf, "%.1f MiB", double(bytes) / double(1 << 20));
  return buf;
}

DeviceLimits device_limits(const Context& context) {
  DeviceLimits out;
  VkPhysicalDeviceMaintenance4Properties m4{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES};
  VkPhysicalDeviceMaintenance3Properties m3{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES, .pNext = &m4};
  VkPhysicalDeviceProperties2 properties{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                         .pNext = &m3};
  vkGetPhysicalDeviceProperties2(context.physical_device(), &properties);
  const VkPhysicalDeviceLimits& l = properties.properties.limits;
  out.device = properties.properties.deviceName;
  out.max_image_2d = l.maxImageDimension2D;
  out.max_image_3d = l.maxImageDimension3D;
  for (int i = 0; i < 3; ++i) out.max_workgroups[i] = l.maxComputeWorkGroupCount[i];
  out.max_allocation = m3.maxMemoryAllocationSize;
  out.max_buffer = m4.maxBufferSize;
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(context.physical_device(), &memory);
  const int device_heap = heap_with(memory, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  const int host_heap =
      heap_with(memory, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (device_heap >= 0) out.device_heap = memory.memoryHeaps[device_heap].size;
  if (host_heap >= 0) out.host_heap = memory.memoryHeaps[host_heap].size;
  out.shared_heap = device_heap == host_heap;
  return out;
}

uint64_t workgroups_for(uint32_t extent, bool volume) {
  const uint64_t local = volume ? 4 : NIMBUS_TILE;
  return (uint64_t(extent) + local - 1) / local;
}

ImageBytes image_memory_bytes(const Context& context, const RenderGraph& graph) {
  return [&context, &graph](uint32_t r) {
    const ResourceDecl& res = graph.resource(r);
    return image_memory_requirements(context, res.image, graph.image_usage(r)).size;
  };
}

FrameNeeds frame_needs(const RenderGraph& graph, bool aliasing, const ImageBytes& image_bytes) {
  FrameNeeds needs;
  auto bytes_of = [&](uint32_t r) {
    const ResourceDecl& res = graph.resource(r);
    if (!res.is_image) return res.buffer.size;
    return image_bytes ? image_bytes(r) : estimate_bytes(res.image);
  };
  CompileOptions options{.aliasing = aliasing};
  options.memory_need = [&](uint32_t r) { return MemoryNeed{bytes_of(r), 1, ~0u}; };
  const Plan plan = compile(graph, options);
  auto allocation = [&](VkDeviceSize bytes, const std::string& name) {
    if (bytes <= needs.largest_allocation) return;
    needs.largest_allocation = bytes;
    needs.largest_allocation_name = name;
  };
  const std::vector<ResourceDecl>& resources = graph.resources();
  for (uint32_t index = 0; index < resources.size(); ++index) {
    const ResourceDecl& r = resources[index];
    if (r.kind == ResourceKind::Imported) {
      if (r.is_image) continue;  // a swapchain image: the window system's memory
      needs.host_bytes += r.buffer.size;
      allocation(r.buffer.size, r.name);
    } else if (r.is_image) {
      needs.images.push_back(r);
      const VkDeviceSize bytes = bytes_of(index);
      if (r.kind == ResourceKind::Persistent) needs.device_bytes += bytes;
      if (r.kind == ResourceKind::History) needs.device_bytes += 2 * bytes;
      allocation(bytes, r.name);
    }
    if (!r.is_image && r.buffer.size > needs.largest_buffer) {
      needs.largest_buffer = r.buffer.size;
      needs.largest_buffer_name = r.name;
    }
  }
  needs.device_bytes += plan.transient_bytes;
  for (size_t s = 0; s < plan.slots.size(); ++s)
    allocation(plan.slots[s].size, "transient memory slot " + std::to_string(s));

  for (uint32_t p : plan.order) {
    const PassDecl& pass = graph.passes()[p];
    if (pass.shader.empty()) continue;  // copies and clears: no workgroups
    DispatchNeed d{pass.name, {1, 1, 1}};
    for (const AccessDecl& a : pass.accesses) {
      const ResourceDecl& r = resources[a.resource];
      if (!r.is_image || (a.access != Access::StorageWrite && a.access != Access::StorageReadWrite))
        continue;
      const uint32_t level = a.mip.value_or(0);
      const uint32_t extent[3] = {std::max(r.image.width >> level, 1u),
                                  std::max(r.image.height >> level, 1u),
                                  std::max(r.image.depth >> level, 1u)};
      for (int i = 0; i < 3; ++i)
        d.groups[i] = std::max(d.groups[i], workgroups_for(extent[i], r.image.is_3d()));
    }
    needs.dispatches.push_back(d);
  }
  return needs;
}

std::optional<std::string> frame_limit_violation(const FrameNeeds& needs,
                                                 const DeviceLimits& limits) {
  for (const ResourceDecl& r : needs.images) {
    const ImageDesc& d = r.image;
    const uint32_t limit = d.is_3d() ? limits.max_image_3d : limits.max_image_2d;
    if (std::max({d.width, d.height, d.is_3d() ? d.depth : 0u}) > limit)
      return "image '" + r.name + "' would be " + extent_text(d) + ", the device's largest " +
             (d.is_3d() ? "3D" : "2D") + " image is " + std::to_string(limit) + " a side";
  }
  for (const DispatchNeed& d : needs.dispatches)
    for (int i = 0; i < 3; ++i)
      if (d.groups[i] > limits.max_workgroups[i])
        return "pass '" + d.pass + "' would dispatch " + std::to_string(d.groups[i]) +
               " workgroups along " + "xyz"[i] + ", the device allows " +
               std::to_string(limits.max_workgroups[i]);
  if (needs.largest_buffer > limits.max_buffer)
    return "buffer '" + needs.largest_buffer_name + "' would hold " +
           limit_bytes_text(needs.largest_buffer) + ", the device's largest buffer is " +
           limit_bytes_text(limits.max_buffer);
  if (needs.largest_allocation > limits.max_allocation)
    return "'" + needs.largest_allocation_name + "' needs one allocation of " +
           limit_bytes_text(needs.largest_allocation) + ", the device allows at most " +
           limit_bytes_text(limits.max_allocation);
  // Every byte of the frame is held at once (one frame in flight, transients at their peak).
  if (limits.shared_heap) {
    const VkDeviceSize total = needs.device_bytes + needs.host_bytes;
    if (total > limits.device_heap)
      return "the frame needs " + limit_bytes_text(total) +
             " of device memory, the device's largest heap has " +
             limit_bytes_text(limits.device_heap);
  } else {
    if (needs.device_bytes > limits.device_heap)
      return "the frame needs " + limit_bytes_text(needs.device_bytes) +
             " of device memory, the device's largest heap has " +
             limit_bytes_text(limits.device_heap);
    if (needs.host_bytes > limits.host_heap)
      return "the frame needs " + limit_bytes_text(needs.host_bytes) +
             " of host-visible memory (readback, staging), the device's host heap has " +
             limit_bytes_text(limits.host_heap);
  }
  return std::nullopt;
}

}  // namespace nimbus
