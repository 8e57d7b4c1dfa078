// The four descriptor types Nimbus's compute shaders use, with their Vulkan values and the names
// error messages print (the ones the GLSL and SPIR-V reflection use, so a message reads the same
// whether it names the pass's side or the shader's).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string_view>

namespace nimbus {

enum class DescriptorType : uint8_t {
  StorageImage,   // image2D/image3D: imageLoad, imageStore
  SampledImage,   // sampler2D/sampler3D: a combined image sampler
  StorageBuffer,  // buffer block (SSBO)
  UniformBuffer,  // uniform block (UBO)
};

constexpr VkDescriptorType vk_descriptor_type(DescriptorType type) {
  switch (type) {
    case DescriptorType::StorageImage:
      return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    case DescriptorType::SampledImage:
      return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case DescriptorType::StorageBuffer:
      return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case DescriptorType::UniformBuffer:
      return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  }
  return VK_DESCRIPTOR_TYPE_MAX_ENUM;
}

constexpr std::string_view descriptor_type_name(DescriptorType type) {
  switch (type) {
    case DescriptorType::StorageImage:
      return "storage image";
    case DescriptorType::SampledImage:
      return "combined image sampler";
    case DescriptorType::StorageBuffer:
      return "storage buffer";
    case DescriptorType::UniformBuffer:
      return "uniform buffer";
  }
  return "unknown descriptor";
}

}  // namespace nimbus
