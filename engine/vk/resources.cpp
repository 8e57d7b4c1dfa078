#include "vk/resources.h"

#include <stdexcept>
#include <utility>

#include "vk/check.h"
#include "vk/context.h"

namespace nimbus {

VkImageCreateInfo image_create_info(const ImageDesc& desc, VkImageUsageFlags usage) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = desc.is_3d() ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.width, desc.height, desc.depth};
  info.mipLevels = desc.mip_levels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  return info;
}

VkMemoryRequirements image_memory_requirements(const Context& context, const ImageDesc& desc,
                                               VkImageUsageFlags usage) {
  const VkImageCreateInfo info = image_create_info(desc, usage);
  const VkDeviceImageMemoryRequirements query{
      .sType = VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS, .pCreateInfo = &info};
  VkMemoryRequirements2 out{.sType = VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
  vkGetDeviceImageMemoryRequirements(context.device(), &query, &out);
  return out.memoryRequirements;
}

Image::Image(const Context& context, const ImageDesc& desc, VkImageUsageFlags usage,
             std::string name)
    : context_(&context), desc_(desc), usage_(usage), name_(std::move(name)) {
  const VkImageCreateInfo info = image_create_info(desc, usage);
  NIMBUS_VK(vkCreateImage(context.device(), &info, nullptr, &image_));
  context.set_name(image_, VK_OBJECT_TYPE_IMAGE, name_);
}

Image::~Image() {
  reset();
}

Image::Image(Image&& other) noexcept {
  *this = std::move(other);
}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    reset();
    context_ = std::exchange(other.context_, nullptr);
    allocator_ = std::exchange(other.allocator_, nullptr);
    owns_image_ = other.owns_image_;
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    mip_views_ = std::move(other.mip_views_);
    other.mip_views_.clear();
    memory_ = std::exchange(other.memory_, {});
    desc_ = other.desc_;
    usage_ = other.usage_;
    name_ = std::move(other.name_);
  }
  return *this;
}

void Image::reset() {
  if (!context_) return;
  if (view_) vkDestroyImageView(context_->device(), view_, nullptr);
  for (VkImageView v : mip_views_) vkDestroyImageView(context_->device(), v, nullptr);
  mip_views_.clear();
  if (image_ && owns_image_) vkDestroyImage(context_->device(), image_, nullptr);
  if (allocator_) allocator_->free(memory_);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  context_ = nullptr;
  allocator_ = nullptr;
}

Image Image::wrap(const Context& context, VkImage image, const ImageDesc& desc,
                  VkImageUsageFlags usage, std::string name) {
  Image out;
  out.context_ = &context;
  out.owns_image_ = false;
  out.image_ = image;
  out.desc_ = desc;
  out.usage_ = usage;
  out.name_ = std::move(name);
  context.set_name(image, VK_OBJECT_TYPE_IMAGE, out.name_);
  out.create_view();
  return out;
}

VkMemoryRequirements Image::memory_requirements() const {
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(context_->device(), image_, &req);
  return req;
}

void Image::allocate(Allocator& allocator) {
  memory_ =
      allocator.allocate(memory_requirements(), MemoryUse::DeviceLocal, "image '" + name_ + "'");
  allocator_ = &allocator;
  NIMBUS_VK(vkBindImageMemory(context_->device(), image_, memory_.memory, 0));
  create_view();
}

void Image::bind(VkDeviceMemory memory, VkDeviceSize offset) {
  NIMBUS_VK(vkBindImageMemory(context_->device(), image_, memory, offset));
  create_view();
}

VkImageSubresourceRange Image::range() const {
  return {VK_IMAGE_ASPECT_COLOR_BIT, 0, desc_.mip_levels, 0, 1};
}

void Image::create_view() {
  // Only shader and attachment access need a view; transfer-only images have none.
  if (!(usage_ & (VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT)))
    return;
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image_;
  info.viewType = desc_.is_3d() ? VK_IMAGE_VIEW_TYPE_3D : VK_IMAGE_VIEW_TYPE_2D;
  info.format = desc_.format;
  info.subresourceRange = range();
  NIMBUS_VK(vkCreateImageView(context_->device(), &info, nullptr, &view_));
  context_->set_name(view_, VK_OBJECT_TYPE_IMAGE_VIEW, name_ + " view");
  if (desc_.mip_levels > 1 && (usage_ & VK_IMAGE_USAGE_STORAGE_BIT)) {
    for (uint32_t level = 0; level < desc_.mip_levels; ++level) {
      info.subresourceRange.baseMipLevel = level;
      info.subresourceRange.levelCount = 1;
      VkImageView v;
      NIMBUS_VK(vkCreateImageView(context_->device(), &info, nullptr, &v));
      context_->set_name(v, VK_OBJECT_TYPE_IMAGE_VIEW, name_ + " mip " + std::to_string(level));
      mip_views_.push_back(v);
    }
  }
}

VkImageView Image::mip_view(uint32_t level) const {
  if (desc_.mip_levels == 1 && level == 0) return view_;
  if (level >= mip_views_.size())
    throw std::logic_error("image '" + name_ + "' has no storage view of mip " +
                           std::to_string(level));
  return mip_views_[level];
}

Buffer::Buffer(const Context& context, Allocator& allocator, VkDeviceSize size,
               VkBufferUsageFlags usage, MemoryUse use, std::string name)
    : context_(&context), allocator_(&allocator), size_(size), name_(std::move(name)) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  NIMBUS_VK(vkCreateBuffer(context.device(), &info, nullptr, &buffer_));
  context.set_name(buffer_, VK_OBJECT_TYPE_BUFFER, name_);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(context.device(), buffer_, &req);
  try {
    memory_ = allocator.allocate(req, use, "buffer '" + name_ + "'");
    NIMBUS_VK(vkBindBufferMemory(context.device(), buffer_, memory_.memory, 0));
  } catch (...) {
    reset();  // a constructor that throws runs no destructor: the VkBuffer would leak
    throw;
  }
}

Buffer::~Buffer() {
  reset();
}

Buffer::Buffer(Buffer&& other) noexcept {
  *this = std::move(other);
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    reset();
    context_ = std::exchange(other.context_, nullptr);
    allocator_ = std::exchange(other.allocator_, nullptr);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    size_ = other.size_;
    memory_ = std::exchange(other.memory_, {});
    name_ = std::move(other.name_);
  }
  return *this;
}

void Buffer::reset() {
  if (!context_) return;
  if (buffer_) vkDestroyBuffer(context_->device(), buffer_, nullptr);
  if (allocator_) allocator_->free(memory_);
  buffer_ = VK_NULL_HANDLE;
  context_ = nullptr;
  allocator_ = nullptr;
}

Samplers::Samplers(const Context& context) : context_(context) {
  const struct {
    VkFilter filter;
    VkSamplerAddressMode mode;
    const char* name;
  } kinds[3] = {
      {VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT, "linear repeat"},
      {VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "linear clamp"},
      {VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "nearest clamp"},
  };
  for (int i = 0; i < 3; ++i) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = kinds[i].filter;
    info.mipmapMode = kinds[i].filter == VK_FILTER_LINEAR ? VK_SAMPLER_MIPMAP_MODE_LINEAR
                                                          : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW = kinds[i].mode;
    info.maxLod = VK_LOD_CLAMP_NONE;
    info.anisotropyEnable = VK_FALSE;
    NIMBUS_VK(vkCreateSampler(context.device(), &info, nullptr, &samplers_[i]));
    context.set_name(samplers_[i], VK_OBJECT_TYPE_SAMPLER, kinds[i].name);
  }
}

Samplers::~Samplers() {
  for (VkSampler s : samplers_)
    if (s) vkDestroySampler(context_.device(), s, nullptr);
}

}  // namespace nimbus
