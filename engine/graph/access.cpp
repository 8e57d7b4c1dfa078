#include "graph/access.h"

#include <array>
#include <cstdio>
#include <string>

namespace nimbus {
namespace {

constexpr VkPipelineStageFlags2 k_compute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 k_transfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;

constexpr VkImageUsageFlags k_storage_image = VK_IMAGE_USAGE_STORAGE_BIT;
constexpr VkBufferUsageFlags k_storage_buffer = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

constexpr std::optional<DescriptorType> k_none = std::nullopt;
constexpr std::optional<DescriptorType> k_storage_img = DescriptorType::StorageImage;
constexpr std::optional<DescriptorType> k_storage_buf = DescriptorType::StorageBuffer;

// Rows in the order of enum Access (checked below).
constexpr std::array<AccessInfo, static_cast<size_t>(Access::Count)> k_table = {{
    // kind, name, stage, access, layout, reads, writes, image_ok, buffer_ok, image usage,
    // buffer usage, image descriptor, buffer descriptor
    {Access::StorageRead, "storage-read", k_compute, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
     VK_IMAGE_LAYOUT_GENERAL, true, false, true, true, k_storage_image, k_storage_buffer,
     k_storage_img, k_storage_buf},
    {Access::StorageWrite, "storage-write", k_compute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
     VK_IMAGE_LAYOUT_GENERAL, false, true, true, true, k_storage_image, k_storage_buffer,
     k_storage_img, k_storage_buf},
    {Access::StorageReadWrite, "storage-read-write", k_compute,
     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
     VK_IMAGE_LAYOUT_GENERAL, true, true, true, true, k_storage_image, k_storage_buffer,
     k_storage_img, k_storage_buf},
    {Access::SampledRead, "sampled-read", k_compute, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, true, false, true, false, VK_IMAGE_USAGE_SAMPLED_BIT,
     0, DescriptorType::SampledImage, k_none},
    {Access::UniformRead, "uniform-read", k_compute, VK_ACCESS_2_UNIFORM_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, true, false, false, true, 0, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
     k_none, DescriptorType::UniformBuffer},
    {Access::TransferSrc, "transfer-src", k_transfer, VK_ACCESS_2_TRANSFER_READ_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, true, false, true, true, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
     VK_BUFFER_USAGE_TRANSFER_SRC_BIT, k_none, k_none},
    {Access::TransferDst, "transfer-dst", k_transfer, VK_ACCESS_2_TRANSFER_WRITE_BIT,
     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, false, true, true, true, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
     VK_BUFFER_USAGE_TRANSFER_DST_BIT, k_none, k_none},
    {Access::HostRead, "host-read", VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, true, false, false, true, 0, 0, k_none, k_none},
    {Access::HostWrite, "host-write", VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
     VK_IMAGE_LAYOUT_UNDEFINED, false, true, false, true, 0, 0, k_none, k_none},
    // Presentation is ordered by semaphores signalled and waited at ALL_COMMANDS: the stage here
    // makes the barriers around it chain with those waits.
    {Access::Present, "present", VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
     VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, true, false, true, false, 0, 0, k_none, k_none},
    {Access::ColorAttachment, "color-attachment", VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
     VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
     VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true, true, true, false,
     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0, k_none, k_none},
}};

// Every enumerator has its row, at its own index: a new Access without a row, or rows out of
// order, fail to compile. (Brace initialisation leaves a missing last row value-initialised,
// with kind StorageRead, which the order check also catches.)
constexpr bool rows_in_enum_order() {
  for (size_t i = 0; i < k_table.size(); ++i)
    if (k_table[i].kind != static_cast<Access>(i) || k_table[i].name.empty()) return false;
  return true;
}
static_assert(rows_in_enum_order(), "k_table needs one row per Access, in enum order");

// A shader-visible access has a descriptor for each kind of resource it allows, and only those.
constexpr bool descriptors_match_resource_kinds() {
  for (const AccessInfo& row : k_table) {
    if (row.image_descriptor && !row.image_ok) return false;
    if (row.buffer_descriptor && !row.buffer_ok) return false;
    if (row.stage == k_compute && row.image_ok != row.image_descriptor.has_value()) return false;
    if (row.stage == k_compute && row.buffer_ok != row.buffer_descriptor.has_value()) return false;
  }
  return true;
}
static_assert(descriptors_match_resource_kinds(),
              "compute accesses need a descriptor per resource kind, others none");

template <typename Flags, size_t N>
std::string join(Flags flags, const std::array<std::pair<Flags, const char*>, N>& names) {
  if (flags == 0) return "NONE";
  std::string out;
  for (const auto& [bit, name] : names) {
    if ((flags & bit) == bit) {
      if (!out.empty()) out += "|";
      out += name;
      flags &= ~bit;
    }
  }
  if (flags) {  // bits without a name, in hex
    char hex[24];
    std::snprintf(hex, sizeof hex, "0x%llx", static_cast<unsigned long long>(flags));
    if (!out.empty()) out += "|";
    out += hex;
  }
  return out;
}

}  // namespace

const AccessInfo& access_info(Access access) {
  return k_table.at(static_cast<size_t>(access));
}

std::optional<DescriptorType> descriptor_for(Access access, bool is_image) {
  const AccessInfo& info = access_info(access);
  return is_image ? info.image_descriptor : info.buffer_descriptor;
}

std::string stage_names(VkPipelineStageFlags2 stages) {
  static const std::array<std::pair<VkPipelineStageFlags2, const char*>, 5> names = {{
      {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, "ALL_COMMANDS"},
      {VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, "COMPUTE"},
      {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, "TRANSFER"},
      {VK_PIPELINE_STAGE_2_HOST_BIT, "HOST"},
      {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, "COLOR_ATTACHMENT"},
  }};
  return join(stages, names);
}

std::string access_names(VkAccessFlags2 access) {
  static const std::array<std::pair<VkAccessFlags2, const char*>, 10> names = {{
      {VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, "COLOR_ATTACHMENT_READ"},
      {VK_ACCESS_2_SHADER_STORAGE_READ_BIT, "STORAGE_READ"},
      {VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, "STORAGE_WRITE"},
      {VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, "SAMPLED_READ"},
      {VK_ACCESS_2_UNIFORM_READ_BIT, "UNIFORM_READ"},
      {VK_ACCESS_2_TRANSFER_READ_BIT, "TRANSFER_READ"},
      {VK_ACCESS_2_TRANSFER_WRITE_BIT, "TRANSFER_WRITE"},
      {VK_ACCESS_2_HOST_READ_BIT, "HOST_READ"},
      {VK_ACCESS_2_HOST_WRITE_BIT, "HOST_WRITE"},
      {VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, "COLOR_ATTACHMENT_WRITE"},
  }};
  return join(access, names);
}

std::string_view layout_name(VkImageLayout layout) {
  switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED:
      return "UNDEFINED";
    case VK_IMAGE_LAYOUT_GENERAL:
      return "GENERAL";
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
      return "SHADER_READ_ONLY";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL:
      return "TRANSFER_SRC";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL:
      return "TRANSFER_DST";
    case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR:
      return "PRESENT_SRC";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
      return "COLOR_ATTACHMENT";
    default:
      return "OTHER";
  }
}

}  // namespace nimbus
