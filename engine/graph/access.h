// The one table of the render graph: how each kind of access a pass declares maps to a pipeline
// stage, an access mask and an image layout (synchronization2 values), and to the descriptor a
// shader sees it through. Every barrier the graph plans and every descriptor it writes is derived
// from these rows; nothing else in Nimbus spells out a stage, access mask or descriptor type.
#pragma once

#include <vulkan/vulkan.h>

#include <optional>
#include <string_view>

#include "vk/descriptor_type.h"

namespace nimbus {

enum class Access : uint8_t {
  StorageRead,       // imageLoad / readonly SSBO in a compute shader
  StorageWrite,      // imageStore / writeonly SSBO: the previous contents are not read
  StorageReadWrite,  // read-modify-write in one pass (atomics, in-place updates)
  SampledRead,       // texture() through a sampler
  UniformRead,       // uniform buffer
  TransferSrc,       // copy source (readback)
  TransferDst,       // copy, clear, update or fill destination
  HostRead,          // read by the CPU after the frame's fence (readback buffers)
  HostWrite,         // written by the CPU before submission (staging buffers)
  Present,           // handed to the swapchain
  ColorAttachment,   // drawn into by a render pass (the UI), loading what is there
  Count,             // not an access: the number of them (keep last)
};

struct AccessInfo {
  Access kind;  // the row's own enumerator, so the table can prove it is in enum order
  std::string_view name;
  VkPipelineStageFlags2 stage;
  VkAccessFlags2 access;
  VkImageLayout layout;  // for images; buffers ignore it
  bool reads;
  bool writes;
  bool image_ok;
  bool buffer_ok;
  VkImageUsageFlags image_usage;    // what an image needs to be created with for this access
  VkBufferUsageFlags buffer_usage;  // ...and a buffer
  // The descriptor a shader reaches an image (buffer) through with this access; none for
  // accesses no shader makes (transfers, host, presentation, attachments).
  std::optional<DescriptorType> image_descriptor;
  std::optional<DescriptorType> buffer_descriptor;
};

const AccessInfo& access_info(Access access);

// The descriptor for `access` of an image or a buffer; nullopt where no shader sees it.
std::optional<DescriptorType> descriptor_for(Access access, bool is_image);

// Short names for printed plans: "COMPUTE", "SHADER_STORAGE_WRITE", "GENERAL".
std::string stage_names(VkPipelineStageFlags2 stages);
std::string access_names(VkAccessFlags2 access);
std::string_view layout_name(VkImageLayout layout);

}  // namespace nimbus
