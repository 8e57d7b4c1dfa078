// GPU images, buffers and samplers as move-only owners. An image's memory is either its own or
// bound from outside (the render graph's aliased memory slots).
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "vk/allocator.h"
#include "vk/image_desc.h"

namespace nimbus {

class Context;

// What an Image of `desc` with `usage` is created with, and the memory it would need, asked of
// the device without creating it (vkGetDeviceImageMemoryRequirements): drivers pad and align,
// so this is what the frame limits check against, not the packed size.
VkImageCreateInfo image_create_info(const ImageDesc& desc, VkImageUsageFlags usage);
VkMemoryRequirements image_memory_requirements(const Context& context, const ImageDesc& desc,
                                               VkImageUsageFlags usage);

class Image {
 public:
  Image() = default;
  // Creates the VkImage only; call bind() or allocate() before use.
  Image(const Context& context, const ImageDesc& desc, VkImageUsageFlags usage, std::string name);
  // Wraps an image owned elsewhere (a swapchain's): creates a view, destroys only the view.
  static Image wrap(const Context& context, VkImage image, const ImageDesc& desc,
                    VkImageUsageFlags usage, std::string name);
  ~Image();
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;

  VkMemoryRequirements memory_requirements() const;
  void allocate(Allocator& allocator);                    // own, dedicated memory
  void bind(VkDeviceMemory memory, VkDeviceSize offset);  // memory owned elsewhere

  VkImage image() const { return image_; }
  VkImageView view() const { return view_; }
  // A view of one mip level (storage images must be bound one level at a time).
  VkImageView mip_view(uint32_t level) const;
  const ImageDesc& desc() const { return desc_; }
  VkImageUsageFlags usage() const { return usage_; }
  const std::string& name() const { return name_; }
  VkImageSubresourceRange range() const;

 private:
  void create_view();
  void reset();
  const Context* context_ = nullptr;
  Allocator* allocator_ = nullptr;
  bool owns_image_ = true;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  std::vector<VkImageView> mip_views_;  // only for storage images with several levels
  Allocation memory_;
  ImageDesc desc_;
  VkImageUsageFlags usage_ = 0;
  std::string name_;
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& context, Allocator& allocator, VkDeviceSize size, VkBufferUsageFlags usage,
         MemoryUse use, std::string name);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;

  VkBuffer buffer() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return memory_.mapped; }
  const std::string& name() const { return name_; }

 private:
  void reset();
  const Context* context_ = nullptr;
  Allocator* allocator_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  Allocation memory_;
  std::string name_;
};

enum class SamplerKind { LinearRepeat, LinearClamp, NearestClamp };

// The few samplers the passes need, created once. No anisotropy: it makes lavapipe's 3D
// sampling ~40x slower and the noise volumes gain nothing from it.
class Samplers {
 public:
  explicit Samplers(const Context& context);
  ~Samplers();
  Samplers(const Samplers&) = delete;
  Samplers& operator=(const Samplers&) = delete;
  VkSampler get(SamplerKind kind) const { return samplers_[static_cast<int>(kind)]; }

 private:
  const Context& context_;
  VkSampler samplers_[3] = {};
};

}  // namespace nimbus
