#include "engine/vulkan/pipelines.h"

#include <cstddef>

#include "engine/vulkan/push_constants.h"
#include "engine/vulkan/vk_status.h"
#include "shaders/embedded_shaders.h"

namespace amloc::vulkan {

Result<PipelineLayout> PipelineLayout::Create(VkDevice device, std::uint32_t max_sets) {
  PipelineLayout self;
  self.device_ = device;
  std::array<VkDescriptorSetLayoutBinding, kBindingCount> bindings{};
  for (std::uint32_t i = 0; i < kBindingCount; ++i) {
    bindings[i].binding = i;
    bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    bindings[i].descriptorCount = 1;
    bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
  }
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = kBindingCount;
  set_info.pBindings = bindings.data();
  AMLOC_VK_RETURN_IF_ERROR(
      vkCreateDescriptorSetLayout(device, &set_info, nullptr, self.set_layout_.Receive(device)),
      "vkCreateDescriptorSetLayout");
  VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, kMaxPushBytes};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = 1;
  const VkDescriptorSetLayout set_layout = self.set_layout_.get();
  info.pSetLayouts = &set_layout;
  info.pushConstantRangeCount = 1;
  info.pPushConstantRanges = &push;
  AMLOC_VK_RETURN_IF_ERROR(
      vkCreatePipelineLayout(device, &info, nullptr, self.layout_.Receive(device)),
      "vkCreatePipelineLayout");
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, max_sets * kBindingCount};
  VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool.maxSets = max_sets;
  pool.poolSizeCount = 1;
  pool.pPoolSizes = &size;
  AMLOC_VK_RETURN_IF_ERROR(
      vkCreateDescriptorPool(device, &pool, nullptr, self.pool_.Receive(device)),
      "vkCreateDescriptorPool");
  return self;
}

Result<VkDescriptorSet> PipelineLayout::AllocateSet(const BindingBuffers& buffers) {
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pool_.get();
  info.descriptorSetCount = 1;
  const VkDescriptorSetLayout set_layout = set_layout_.get();
  info.pSetLayouts = &set_layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  AMLOC_VK_RETURN_IF_ERROR(vkAllocateDescriptorSets(device_, &info, &set),
                           "vkAllocateDescriptorSets");
  WriteSet(set, buffers);
  return set;
}

void PipelineLayout::WriteSet(VkDescriptorSet set, const BindingBuffers& buffers) const {
  std::array<VkDescriptorBufferInfo, kBindingCount> infos{};
  std::array<VkWriteDescriptorSet, kBindingCount> writes{};
  for (std::uint32_t i = 0; i < kBindingCount; ++i) {
    infos[i] = VkDescriptorBufferInfo{buffers[i], 0, VK_WHOLE_SIZE};
    writes[i] = VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device_, kBindingCount, writes.data(), 0, nullptr);
}

Result<ComputePipeline> ComputePipeline::Create(VkDevice device, const PipelineLayout& layout,
                                                const std::string& name,
                                                const SpecConstants& spec) {
  const shaders::SpirvBlob* blob = shaders::FindSpirv(name);
  if (blob == nullptr) return MakeError("vulkan: no embedded shader '" + name + "'");
  ComputePipeline self;
  self.layout_ = layout.handle();
  self.name_ = name;
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = blob->word_count * sizeof(std::uint32_t);
  module_info.pCode = blob->words;
  VkShaderModule module = VK_NULL_HANDLE;
  AMLOC_VK_RETURN_IF_ERROR(vkCreateShaderModule(device, &module_info, nullptr, &module),
                           "vkCreateShaderModule(" + name + ")");
  const std::array<VkSpecializationMapEntry, 4> entries = {{
      {0, offsetof(SpecConstants, workgroup_size), sizeof(std::uint32_t)},
      {1, offsetof(SpecConstants, items), sizeof(std::uint32_t)},
      {2, offsetof(SpecConstants, bin_bytes), sizeof(std::uint32_t)},
      {3, offsetof(SpecConstants, max_bins), sizeof(std::uint32_t)},
  }};
  VkSpecializationInfo spec_info{static_cast<std::uint32_t>(entries.size()), entries.data(),
                                 sizeof(SpecConstants), &spec};
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = VkPipelineShaderStageCreateInfo{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = &spec_info;
  info.layout = layout.handle();
  const VkResult created = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr,
                                                    self.pipeline_.Receive(device));
  vkDestroyShaderModule(device, module, nullptr);
  AMLOC_VK_RETURN_IF_ERROR(created, "vkCreateComputePipelines(" + name + ")");
  return self;
}

}  // namespace amloc::vulkan
