// Executes a compiled render graph on the GPU: creates the transient and history images, binds
// aliased transients to shared memory slots, and records each frame's barriers (from the plan)
// and passes (their execute callbacks) into a command buffer.
#pragma once

#include <array>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <vector>

#include "graph/plan.h"
#include "graph/render_graph.h"
#include "vk/allocator.h"
#include "vk/compute_pipeline.h"
#include "vk/descriptor_arena.h"
#include "vk/resources.h"

namespace nimbus {

class Context;
class GpuGraph;

// One descriptor of a dispatch: binding i of set 0 is the i-th Bind in the list.
struct Bind {
  BindingType type;
  uint32_t resource;
  HistorySlot slot = HistorySlot::Current;
  SamplerKind sampler = SamplerKind::LinearClamp;
  int mip = -1;  // storage images: bind this mip level only (-1: the whole image, level 0)

  static Bind storage(ImageHandle h) { return {BindingType::StorageImage, h.index}; }
  static Bind sampled(ImageHandle h, SamplerKind s = SamplerKind::LinearClamp) {
    return {BindingType::SampledImage, h.index, HistorySlot::Current, s};
  }
  // The previous frame of a history image, sampled or as a storage image.
  static Bind history(ImageHandle h, SamplerKind s = SamplerKind::LinearClamp) {
    return {BindingType::SampledImage, h.index, HistorySlot::Previous, s};
  }
  static Bind history_storage(ImageHandle h) {
    return {BindingType::StorageImage, h.index, HistorySlot::Previous};
  }
  static Bind storage_mip(ImageHandle h, uint32_t level) {
    return {BindingType::StorageImage, h.index, HistorySlot::Current, SamplerKind::LinearClamp,
            static_cast<int>(level)};
  }
  static Bind storage(BufferHandle h) { return {BindingType::StorageBuffer, h.index}; }
  static Bind uniform(BufferHandle h) { return {BindingType::UniformBuffer, h.index}; }
};

// What a pass's execute callback gets: its command buffer and the physical resources it
// declared. Asking for a resource the pass did not declare is a logic error (thrown).
class PassContext {
 public:
  VkCommandBuffer cmd() const { return cmd_; }
  uint64_t frame() const { return frame_; }
  const Context& context() const { return context_; }
  const Image& image(ImageHandle h, HistorySlot slot = HistorySlot::Current) const;
  const Buffer& buffer(BufferHandle h) const;

  // Binds pipeline and descriptors, pushes constants and dispatches `groups` workgroups.
  void dispatch(const ComputePipeline& pipeline, std::initializer_list<Bind> binds,
                const void* push, uint32_t push_bytes, uint32_t groups_x, uint32_t groups_y,
                uint32_t groups_z = 1) const;
  // For pipelines without push constants.
  struct NoPush {};
  void dispatch(const ComputePipeline& pipeline, std::initializer_list<Bind> binds, NoPush,
                uint32_t groups_x, uint32_t groups_y, uint32_t groups_z = 1) const {
    dispatch(pipeline, binds, nullptr, 0, groups_x, groups_y, groups_z);
  }
  template <typename Push>
  void dispatch(const ComputePipeline& pipeline, std::initializer_list<Bind> binds,
                const Push& push, uint32_t groups_x, uint32_t groups_y,
                uint32_t groups_z = 1) const {
    dispatch(pipeline, binds, &push, sizeof(Push), groups_x, groups_y, groups_z);
  }
  static uint32_t groups(uint32_t size, uint32_t local) { return (size + local - 1) / local; }

 private:
  friend class GpuGraph;
  PassContext(const GpuGraph& graph, const Context& context, uint32_t pass, VkCommandBuffer cmd,
              uint64_t frame)
      : graph_(graph), context_(context), pass_(pass), cmd_(cmd), frame_(frame) {}
  const AccessDecl& declared(uint32_t resource, HistorySlot slot) const;

  const GpuGraph& graph_;
  const Context& context_;
  uint32_t pass_;
  VkCommandBuffer cmd_;
  uint64_t frame_;
};

class GpuGraph {
 public:
  // Called around every recorded pass (timing capture hooks in here).
  using PassHook = std::function<void(VkCommandBuffer, uint32_t pass, bool begin)>;

  GpuGraph(const Context& context, Allocator& allocator, const Samplers& samplers,
           RenderGraph graph);
  ~GpuGraph();

  // Physical objects for imported resources; they must outlive the GpuGraph.
  void bind_import(ImageHandle h, const Image& image);
  void bind_import(BufferHandle h, const Buffer& buffer);

  // Compiles with the device's real memory requirements and creates every graph-owned resource.
  void build(CompileOptions options = {});

  // Records frame `frame` (0 = first: clears history, runs run-once passes).
  void record(VkCommandBuffer cmd, uint64_t frame) const;

  void set_pass_hook(PassHook hook) { hook_ = std::move(hook); }

  const RenderGraph& graph() const { return graph_; }
  const Plan& plan() const { return plan_; }
  // Physical image of a resource in a given frame.
  const Image& image(uint32_t resource, HistorySlot slot, uint64_t frame) const;
  const Buffer& buffer(uint32_t resource) const;
  VkSampler sampler(SamplerKind kind) const { return samplers_.get(kind); }
  DescriptorArena& descriptors() const { return descriptors_; }

  // Tests only: the plan the GPU executes, to break on purpose and see validation object.
  Plan& plan_for_testing() { return plan_; }

 private:
  void emit_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers,
                     uint64_t frame) const;

  const Context& context_;
  Allocator& allocator_;
  const Samplers& samplers_;
  RenderGraph graph_;
  Plan plan_;
  bool built_ = false;
  PassHook hook_;
  mutable DescriptorArena descriptors_;

  std::map<uint32_t, const Image*> imported_images_;
  std::map<uint32_t, const Buffer*> imported_buffers_;
  std::map<uint32_t, Image> transient_images_;
  std::map<uint32_t, Buffer> owned_buffers_;
  std::map<uint32_t, std::array<Image, 2>> history_images_;
  std::vector<Allocation> slot_memory_;
};

}  // namespace nimbus
