#include "vk/compute_pipeline.h"

#include <stdexcept>

#include "vk/check.h"
#include "vk/context.h"

namespace nimbus {
ComputePipeline::ComputePipeline(const Context& context, std::string name,
                                 std::span<const uint32_t> spirv, PipelineLayoutDesc layout,
                                 const SpecialisationConstants& constants)
    : context_(context), name_(std::move(name)), desc_(std::move(layout)) {
  VkDevice device = context.device();
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (uint32_t i = 0; i < desc_.bindings.size(); ++i)
    bindings.push_back(
        {i, vk_descriptor_type(desc_.bindings[i]), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = static_cast<uint32_t>(bindings.size());
  set_info.pBindings = bindings.data();
  NIMBUS_VK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set_layout_));

  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, desc_.push_constant_bytes};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout_;
  layout_info.pushConstantRangeCount = desc_.push_constant_bytes ? 1 : 0;
  layout_info.pPushConstantRanges = &push;
  NIMBUS_VK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout_));

  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size_bytes();
  module_info.pCode = spirv.data();
  VkShaderModule module;
  NIMBUS_VK(vkCreateShaderModule(device, &module_info, nullptr, &module));

  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<uint32_t> values;
  for (const SpecialisationConstant& c : constants) {
    entries.push_back({c.id, uint32_t(values.size() * sizeof(uint32_t)), sizeof(uint32_t)});
    values.push_back(c.value);
  }
  VkSpecializationInfo specialisation{uint32_t(entries.size()), entries.data(),
                                      values.size() * sizeof(uint32_t), values.data()};
  if (!constants.empty()) info.stage.pSpecializationInfo = &specialisation;
  info.layout = layout_;
  VkResult result = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
  vkDestroyShaderModule(device, module, nullptr);
  NIMBUS_VK(result);
  context.set_name(pipeline_, VK_OBJECT_TYPE_PIPELINE, name_);
}

ComputePipeline::~ComputePipeline() {
  VkDevice device = context_.device();
  vkDestroyPipeline(device, pipeline_, nullptr);
  vkDestroyPipelineLayout(device, layout_, nullptr);
  vkDestroyDescriptorSetLayout(device, set_layout_, nullptr);
}

PipelineCache::PipelineCache(const Context& context, SpirvLookup lookup,
                             ReflectionLookup reflection)
    : context_(context), lookup_(std::move(lookup)), reflection_(std::move(reflection)) {}

const ComputePipeline& PipelineCache::get(const std::string& shader,
                                          const PipelineLayoutDesc& layout,
                                          const SpecialisationConstants& constants) {
  const std::string key =
      constants.empty() ? shader : shader + "[" + specialisation_suffix(constants) + "]";
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) {
    if (!(it->second->layout_desc() == layout))
      throw std::logic_error("shader '" + shader + "' requested with two different layouts");
    return *it->second;
  }
  std::span<const uint32_t> spirv = lookup_(shader);
  if (spirv.empty()) throw std::logic_error("no embedded SPIR-V for shader '" + shader + "'");
  auto pipeline = std::make_unique<ComputePipeline>(context_, key, spirv, layout, constants);
  return *pipelines_.emplace(key, std::move(pipeline)).first->second;
}

}  // namespace nimbus
