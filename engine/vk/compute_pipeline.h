// Compute pipelines with one descriptor set (set 0) and optional push constants. The binding list
// is declared next to the pass that uses the shader; the validation layer checks it against the
// SPIR-V.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace nimbus {

class Context;

enum class BindingType : uint8_t { StorageImage, SampledImage, StorageBuffer, UniformBuffer };

struct PipelineLayoutDesc {
  std::vector<BindingType> bindings;  // binding i of set 0
  uint32_t push_constant_bytes = 0;
  bool operator==(const PipelineLayoutDesc&) const = default;
};

class ComputePipeline {
 public:
  ComputePipeline(const Context& context, std::string name, std::span<const uint32_t> spirv,
                  PipelineLayoutDesc layout);
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  VkPipeline pipeline() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSetLayout set_layout() const { return set_layout_; }
  const PipelineLayoutDesc& layout_desc() const { return desc_; }
  const std::string& name() const { return name_; }

 private:
  const Context& context_;
  std::string name_;
  PipelineLayoutDesc desc_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

using SpirvLookup = std::function<std::span<const uint32_t>(std::string_view)>;

// Creates each pipeline once, by shader name, from an embedded SPIR-V registry.
class PipelineCache {
 public:
  PipelineCache(const Context& context, SpirvLookup lookup);
  const ComputePipeline& get(const std::string& shader, const PipelineLayoutDesc& layout);

 private:
  const Context& context_;
  SpirvLookup lookup_;
  std::map<std::string, std::unique_ptr<ComputePipeline>> pipelines_;
};

}  // namespace nimbus
