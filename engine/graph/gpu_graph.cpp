#include "graph/gpu_graph.h"

#include <algorithm>
#include <stdexcept>

#include "graph/shader_check.h"
#include "vk/check.h"
#include "vk/context.h"

namespace nimbus {

// ---- PassContext ------------------------------------------------------------------------------

const AccessDecl& PassContext::declared(uint32_t resource, HistorySlot slot) const {
  const PassDecl& pass = graph_.graph().passes()[pass_];
  for (const AccessDecl& a : pass.accesses)
    if (a.resource == resource && a.slot == slot) return a;
  throw std::logic_error(
      "pass '" + pass.name + "' uses '" + graph_.graph().resource(resource).name +
      (slot == HistorySlot::Previous ? "' (previous)" : "'") + " without declaring it");
}

const Image& PassContext::image(ImageHandle h, HistorySlot slot) const {
  declared(h.index, slot);
  return graph_.image(h.index, slot, frame_);
}

const Buffer& PassContext::buffer(BufferHandle h) const {
  declared(h.index, HistorySlot::Current);
  return graph_.buffer(h.index);
}

void PassContext::record_dispatch(const void* push, uint32_t push_bytes,
                                  const std::type_info* push_type, uint32_t groups_x,
                                  uint32_t groups_y, uint32_t groups_z) const {
  const PassDecl& pass = graph_.graph().passes()[pass_];
  const ComputePipeline* pipeline = graph_.pipeline(pass_);
  if (!pipeline) throw std::logic_error("pass '" + pass.name + "' dispatches but names no shader");
  if (push_bytes != pass.push_bytes)
    throw std::logic_error("pass '" + pass.name + "' pushes " + std::to_string(push_bytes) +
                           " bytes to '" + pass.shader + "', but declares " +
                           std::to_string(pass.push_bytes));
  // Same size is not enough where the pass named its struct: a different struct would reach
  // the shader's fields at the wrong offsets.
  if (push_type && pass.push_type && *push_type != *pass.push_type)
    throw std::logic_error("pass '" + pass.name +
                           "' pushes a struct other than the one it "
                           "declares with push<>()");

  // One write per declaration the shader sees, at the binding the declaration took.
  std::vector<VkDescriptorImageInfo> images(pass.binding_count);
  std::vector<VkDescriptorBufferInfo> buffers(pass.binding_count);
  std::vector<VkWriteDescriptorSet> writes;
  for (const AccessDecl& a : pass.accesses) {
    if (!a.descriptor) continue;
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = a.binding;
    w.descriptorCount = 1;
    w.descriptorType = vk_descriptor_type(*a.descriptor);
    switch (*a.descriptor) {
      case DescriptorType::StorageImage:
      case DescriptorType::SampledImage: {
        const Image& img = graph_.image(a.resource, a.slot, frame_);
        bool sampled = *a.descriptor == DescriptorType::SampledImage;
        // Storage descriptors take one mip level; sampled ones see the whole chain.
        VkImageView view = sampled ? img.view() : img.mip_view(a.mip.value_or(0));
        images[a.binding] = {sampled ? graph_.sampler(a.sampler) : VK_NULL_HANDLE, view,
                             access_info(a.access).layout};
        w.pImageInfo = &images[a.binding];
        break;
      }
      case DescriptorType::StorageBuffer:
      case DescriptorType::UniformBuffer:
        buffers[a.binding] = {graph_.buffer(a.resource).buffer(), 0, VK_WHOLE_SIZE};
        w.pBufferInfo = &buffers[a.binding];
        break;
    }
    writes.push_back(w);
  }
  vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline->pipeline());
  if (!writes.empty()) {
    VkDescriptorSet set = graph_.descriptors().allocate(pipeline->set_layout());
    for (VkWriteDescriptorSet& w : writes) w.dstSet = set;
    vkUpdateDescriptorSets(context_.device(), static_cast<uint32_t>(writes.size()), writes.data(),
                           0, nullptr);
    vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline->layout(), 0, 1, &set, 0,
                            nullptr);
  }
  if (push_bytes)
    vkCmdPushConstants(cmd_, pipeline->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes, push);
  vkCmdDispatch(cmd_, groups_x, groups_y, groups_z);
}

// ---- GpuGraph ---------------------------------------------------------------------------------

GpuGraph::GpuGraph(const Context& context, Allocator& allocator, const Samplers& samplers,
                   PipelineCache& pipelines, RenderGraph graph, PersistentStore* store)
    : context_(context),
      allocator_(allocator),
      samplers_(samplers),
      pipelines_(pipelines),
      graph_(std::move(graph)),
      store_(store),
      descriptors_(context) {}

GpuGraph::~GpuGraph() {
  transient_images_.clear();  // images before the memory they are bound to
  for (Allocation& a : slot_memory_) allocator_.free(a);
}

void GpuGraph::bind_import(ImageHandle h, const Image& image) {
  const ResourceDecl& r = graph_.resource(h.index);
  if (r.kind != ResourceKind::Imported || !r.is_image)
    throw GraphError("'" + r.name + "' is not an imported image");
  if (!(image.desc() == r.image))
    throw GraphError("image bound to '" + r.name + "' differs from its declaration (" +
                     std::to_string(image.desc().width) + "x" +
                     std::to_string(image.desc().height) + " " + format_name(image.desc().format) +
                     ")");
  imported_images_[h.index] = &image;
}

void GpuGraph::bind_import(BufferHandle h, const Buffer& buffer) {
  const ResourceDecl& r = graph_.resource(h.index);
  if (r.kind != ResourceKind::Imported || r.is_image)
    throw GraphError("'" + r.name + "' is not an imported buffer");
  if (buffer.size() < r.buffer.size)
    throw GraphError("buffer bound to '" + r.name + "' is smaller than declared");
  imported_buffers_[h.index] = &buffer;
}

void GpuGraph::build(CompileOptions options) {
  if (built_) throw std::logic_error("GpuGraph::build called twice");
  if (pipelines_.reflection()) check_shaders(graph_, pipelines_.reflection());
  // A first compile tells which resources are alive; their GPU objects then report the real
  // memory requirements the final plan aliases with.
  Plan draft = compile(graph_, {.aliasing = options.aliasing});
  const auto& resources = graph_.resources();
  for (uint32_t r = 0; r < resources.size(); ++r) {
    const ResourceDecl& res = resources[r];
    if (draft.lifetimes[r].first < 0) continue;
    switch (res.kind) {
      case ResourceKind::Transient:
        if (res.is_image)
          transient_images_.emplace(r, Image(context_, res.image, graph_.image_usage(r), res.name));
        else
          owned_buffers_.emplace(
              r, Buffer(context_, allocator_, res.buffer.size, graph_.buffer_usage(r),
                        MemoryUse::DeviceLocal, res.name));
        break;
      case ResourceKind::History: {
        std::array<Image, 2> pair;
        for (int i = 0; i < 2; ++i) {
          pair[i] = Image(context_, res.image, graph_.image_usage(r),
                          res.name + " (history " + std::to_string(i) + ")");
          pair[i].allocate(allocator_);
        }
        history_images_.emplace(r, std::move(pair));
        break;
      }
      case ResourceKind::Imported:
        if (res.is_image ? !imported_images_.count(r) : !imported_buffers_.count(r))
          throw GraphError("imported '" + res.name + "' has no GPU object (bind_import)");
        break;
      case ResourceKind::Persistent:
        if (!store_)
          throw GraphError("persistent '" + res.name + "' needs a PersistentStore (GpuGraph)");
        persistent_images_[r] = store_->acquire(res.name, res.image, graph_.image_usage(r));
        if (store_->holds(res.name, res.key, *res.final_access)) options.up_to_date.push_back(r);
        break;
    }
  }
  options.memory_need = [this](uint32_t r) {
    auto it = transient_images_.find(r);
    if (it == transient_images_.end()) return MemoryNeed{graph_.resource(r).buffer.size, 1, ~0u};
    VkMemoryRequirements req = it->second.memory_requirements();
    return MemoryNeed{req.size, req.alignment, req.memoryTypeBits};
  };
  plan_ = compile(graph_, options);

  for (size_t s = 0; s < plan_.slots.size(); ++s) {
    const MemorySlot& slot = plan_.slots[s];
    if (!resources[slot.resources.front()].is_image) continue;  // buffers own their memory
    std::string what = "transient slot " + std::to_string(s) + " (";
    for (size_t i = 0; i < slot.resources.size(); ++i)
      what += (i ? ", " : "") + resources[slot.resources[i]].name;
    what += ")";
    Allocation memory = allocator_.allocate({slot.size, slot.alignment, slot.type_bits},
                                            MemoryUse::DeviceLocal, what);
    for (uint32_t r : slot.resources) transient_images_.at(r).bind(memory.memory, 0);
    slot_memory_.push_back(memory);
  }

  pipelines_of_pass_.assign(graph_.passes().size(), nullptr);
  for (uint32_t p : plan_.order) {
    const PassDecl& pass = graph_.passes()[p];
    if (!pass.shader.empty())
      pipelines_of_pass_[p] =
          &pipelines_.get(pass.shader, {pass.descriptor_layout(), pass.push_bytes}, pass.constants);
  }
  built_ = true;
}

const Image& GpuGraph::image(uint32_t resource, HistorySlot slot, uint64_t frame) const {
  switch (graph_.resource(resource).kind) {
    case ResourceKind::Transient:
      return transient_images_.at(resource);
    case ResourceKind::Imported:
      return *imported_images_.at(resource);
    case ResourceKind::History:
      return history_images_.at(resource)[history_image_index(frame, slot)];
    case ResourceKind::Persistent:
      return *persistent_images_.at(resource);
  }
  throw std::logic_error("bad resource kind");
}

const Buffer& GpuGraph::buffer(uint32_t resource) const {
  if (graph_.resource(resource).kind == ResourceKind::Imported)
    return *imported_buffers_.at(resource);
  return owned_buffers_.at(resource);
}

void GpuGraph::emit_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers,
                             uint64_t frame) const {
  if (barriers.empty()) return;
  std::vector<VkImageMemoryBarrier2> images;
  std::vector<VkBufferMemoryBarrier2> buffers;
  for (const Barrier& b : barriers) {
    if (b.is_image) {
      const Image& img = image(b.resource, b.slot, frame);
      VkImageMemoryBarrier2 ib{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
      ib.srcStageMask = b.src_stage;
      ib.srcAccessMask = b.src_access;
      ib.dstStageMask = b.dst_stage;
      ib.dstAccessMask = b.dst_access;
      ib.oldLayout = b.old_layout;
      ib.newLayout = b.new_layout;
      ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      ib.image = img.image();
      ib.subresourceRange = img.range();
      images.push_back(ib);
    } else {
      VkBufferMemoryBarrier2 bb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
      bb.srcStageMask = b.src_stage;
      bb.srcAccessMask = b.src_access;
      bb.dstStageMask = b.dst_stage;
      bb.dstAccessMask = b.dst_access;
      bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      bb.buffer = buffer(b.resource).buffer();
      bb.size = VK_WHOLE_SIZE;
      buffers.push_back(bb);
    }
  }
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = static_cast<uint32_t>(images.size());
  dep.pImageMemoryBarriers = images.data();
  dep.bufferMemoryBarrierCount = static_cast<uint32_t>(buffers.size());
  dep.pBufferMemoryBarriers = buffers.data();
  vkCmdPipelineBarrier2(cmd, &dep);
}

void GpuGraph::check_persistent(bool first_frame) const {
  for (const auto& [r, image] : persistent_images_) {
    const ResourceDecl& res = graph_.resource(r);
    bool remade = store_->image(res.name) != image.get();
    bool made_here = first_frame && std::find(plan_.produced.begin(), plan_.produced.end(), r) !=
                                        plan_.produced.end();
    if (remade || (!made_here && !store_->holds(res.name, res.key, *res.final_access)))
      throw std::logic_error("persistent image '" + res.name +
                             "' was remade by another graph since this one was built; rebuild it");
  }
}

void GpuGraph::record(VkCommandBuffer cmd, uint64_t frame) const {
  if (!built_) throw std::logic_error("GpuGraph::record before build");
  check_persistent(frame == 0);
  const FramePlan& fp = plan_.frame(frame);
  descriptors_.begin_frame(frame);
  for (const Step& step : fp.steps) {
    if (step.kind == StepKind::ClearHistory) {
      const Image& img = image(step.index, HistorySlot::Previous, frame);
      context_.begin_label(cmd, "clear history " + graph_.resource(step.index).name);
      emit_barriers(cmd, step.barriers, frame);
      VkClearColorValue zero{};
      VkImageSubresourceRange range = img.range();
      vkCmdClearColorImage(cmd, img.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1,
                           &range);
      context_.end_label(cmd);
      continue;
    }
    const PassDecl& pass = graph_.passes()[step.index];
    context_.begin_label(cmd, pass.name);
    emit_barriers(cmd, step.barriers, frame);
    if (hook_) hook_(cmd, step.index, true);
    if (pass.execute) {
      PassContext ctx(*this, context_, step.index, cmd, frame);
      pass.execute(ctx);
    }
    if (hook_) hook_(cmd, step.index, false);
    context_.end_label(cmd);
  }
  if (!fp.final_barriers.empty()) {
    context_.begin_label(cmd, "end of frame");
    emit_barriers(cmd, fp.final_barriers, frame);
    context_.end_label(cmd);
  }
  if (frame == 0)
    for (uint32_t r : plan_.produced) {
      const ResourceDecl& res = graph_.resource(r);
      store_->produced(res.name, res.key, *res.final_access);
    }
}

}  // namespace nimbus
