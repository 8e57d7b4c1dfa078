// Compute pipelines with one descriptor set (set 0) and optional push constants. The render graph
// derives each layout from the declarations of the pass that uses the shader and checks it
// against the shader's reflection (graph/shader_check.h) before it asks for the pipeline.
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

#include "vk/descriptor_type.h"
#include "vk/specialisation.h"

namespace nimbus {

class Context;

struct PipelineLayoutDesc {
  std::vector<DescriptorType> bindings;  // binding i of set 0
  uint32_t push_constant_bytes = 0;
  bool operator==(const PipelineLayoutDesc&) const = default;
};

class ComputePipeline {
 public:
  ComputePipeline(const Context& context, std::string name, std::span<const uint32_t> spirv,
                  PipelineLayoutDesc layout, const SpecialisationConstants& constants = {});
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

// A shader library's contents by shader name (the file name without extension): its SPIR-V words,
// and spirv-cross's JSON reflection of them. Both are empty for an unknown name.
using SpirvLookup = std::function<std::span<const uint32_t>(std::string_view)>;
using ReflectionLookup = std::function<std::string_view(std::string_view)>;

// Creates each pipeline once, by shader name and specialisation constants, from an embedded
// SPIR-V registry.
class PipelineCache {
 public:
  // Without `reflection`, shaders are not checked against the passes that use them.
  PipelineCache(const Context& context, SpirvLookup lookup, ReflectionLookup reflection = {});
  const ComputePipeline& get(const std::string& shader, const PipelineLayoutDesc& layout,
                             const SpecialisationConstants& constants = {});
  const ReflectionLookup& reflection() const { return reflection_; }

 private:
  const Context& context_;
  SpirvLookup lookup_;
  ReflectionLookup reflection_;
  std::map<std::string, std::unique_ptr<ComputePipeline>> pipelines_;
};

}  // namespace nimbus
