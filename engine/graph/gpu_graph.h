// Executes a compiled render graph on the GPU: creates the transient and history images and the
// passes' pipelines, takes the persistent images from a PersistentStore, binds aliased
// transients to shared memory slots, and records each frame's barriers (from the plan) and
// passes (their execute callbacks, whose dispatches get descriptors written from the pass's
// declarations) into a command buffer.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "graph/persistent_store.h"
#include "graph/plan.h"
#include "graph/render_graph.h"
#include "vk/allocator.h"
#include "vk/compute_pipeline.h"
#include "vk/descriptor_arena.h"
#include "vk/resources.h"

namespace nimbus {

class Context;
class GpuGraph;

// What a pass's execute callback gets: its command buffer and the physical resources it
// declared. Asking for a resource the pass did not declare is a logic error (thrown).
class PassContext {
 public:
  VkCommandBuffer cmd() const { return cmd_; }
  uint64_t frame() const { return frame_; }
  const Context& context() const { return context_; }
  const Image& image(ImageHandle h, HistorySlot slot = HistorySlot::Current) const;
  const Buffer& buffer(BufferHandle h) const;

  // Binds the pass's pipeline (its shader()) and a descriptor set written from its declarations,
  // pushes `push` (its push<>() struct) and dispatches `groups` workgroups.
  template <typename Push>
  requires std::is_class_v<Push> && std::is_trivially_copyable_v<Push>
  void dispatch(const Push& push, uint32_t groups_x, uint32_t groups_y,
                uint32_t groups_z = 1) const {
    record_dispatch(&push, sizeof(Push), &typeid(Push), groups_x, groups_y, groups_z);
  }
  // For shaders without push constants.
  void dispatch(uint32_t groups_x, uint32_t groups_y, uint32_t groups_z = 1) const {
    record_dispatch(nullptr, 0, nullptr, groups_x, groups_y, groups_z);
  }
  static uint32_t groups(uint32_t size, uint32_t local) { return (size + local - 1) / local; }

 private:
  friend class GpuGraph;
  PassContext(const GpuGraph& graph, const Context& context, uint32_t pass, VkCommandBuffer cmd,
              uint64_t frame)
      : graph_(graph), context_(context), pass_(pass), cmd_(cmd), frame_(frame) {}
  const AccessDecl& declared(uint32_t resource, HistorySlot slot) const;
  void record_dispatch(const void* push, uint32_t push_bytes, const std::type_info* push_type,
                       uint32_t groups_x, uint32_t groups_y, uint32_t groups_z) const;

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

  // `pipelines` provides the passes' shaders (and, with reflection, checks them); it must
  // outlive the GpuGraph. `store` keeps the persistent images; a graph that declares any needs one.
  GpuGraph(const Context& context, Allocator& allocator, const Samplers& samplers,
           PipelineCache& pipelines, RenderGraph graph, PersistentStore* store = nullptr);
  ~GpuGraph();

  // Physical objects for imported resources; they must outlive the GpuGraph.
  void bind_import(ImageHandle h, const Image& image);
  void bind_import(BufferHandle h, const Buffer& buffer);

  // Checks every pass's declarations against its shader's reflection (GraphError naming pass,
  // binding and both types), compiles with the device's real memory requirements, and creates
  // every graph-owned resource and the live passes' pipelines. Persistent images the store holds
  // with the declared key are up to date (options.up_to_date is filled in here).
  void build(CompileOptions options = {});

  // Records frame `frame` (0 = first: clears history, runs the producers of out-of-date
  // persistent images, after which the store holds their keys). Throws if another graph has
  // remade one of this graph's persistent images since.
  void record(VkCommandBuffer cmd, uint64_t frame) const;

  void set_pass_hook(PassHook hook) { hook_ = std::move(hook); }

  const RenderGraph& graph() const { return graph_; }
  const Plan& plan() const { return plan_; }
  // Physical image of a resource in a given frame.
  const Image& image(uint32_t resource, HistorySlot slot, uint64_t frame) const;
  const Buffer& buffer(uint32_t resource) const;
  VkSampler sampler(SamplerKind kind) const { return samplers_.get(kind); }
  // The pipeline of a live pass that names a shader, else null.
  const ComputePipeline* pipeline(uint32_t pass) const { return pipelines_of_pass_.at(pass); }
  DescriptorArena& descriptors() const { return descriptors_; }

  // Tests only: the plan the GPU executes, to break on purpose and see validation object.
  Plan& plan_for_testing() { return plan_; }

 private:
  void emit_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers,
                     uint64_t frame) const;
  void check_persistent(bool first_frame) const;

  const Context& context_;
  Allocator& allocator_;
  const Samplers& samplers_;
  PipelineCache& pipelines_;
  RenderGraph graph_;
  std::vector<const ComputePipeline*> pipelines_of_pass_;
  Plan plan_;
  PersistentStore* store_;
  bool built_ = false;
  PassHook hook_;
  mutable DescriptorArena descriptors_;

  std::map<uint32_t, const Image*> imported_images_;
  std::map<uint32_t, const Buffer*> imported_buffers_;
  std::map<uint32_t, Image> transient_images_;
  std::map<uint32_t, Buffer> owned_buffers_;
  std::map<uint32_t, std::array<Image, 2>> history_images_;
  std::map<uint32_t, std::shared_ptr<const Image>> persistent_images_;
  std::vector<Allocation> slot_memory_;
};

}  // namespace nimbus
