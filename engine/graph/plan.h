// The compiled render graph: pass order after culling, every barrier and layout transition of
// every frame, transient lifetimes and the memory slots transients share.
//
// Barriers are derived by simulating the frames over the synchronisation state of each piece of
// memory (a transient memory slot, an imported resource, each of a history resource's two
// images), with every stage/access/layout taken from the access table. Frame 0 differs from
// later ones (history is cleared, the producers of out-of-date persistent images run, imported
// and up-to-date persistent resources start in their declared state); the plan holds frames
// until they repeat, and frame(i) returns the one for frame i.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "graph/render_graph.h"

namespace nimbus {

struct Barrier {
  uint32_t resource = 0;
  HistorySlot slot = HistorySlot::Current;
  bool is_image = true;
  VkPipelineStageFlags2 src_stage = 0;
  VkAccessFlags2 src_access = 0;
  VkPipelineStageFlags2 dst_stage = 0;
  VkAccessFlags2 dst_access = 0;
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  int aliased_from = -1;  // transient whose memory this image takes over, or -1
  bool operator==(const Barrier&) const = default;
};

enum class StepKind : uint8_t { Pass, ClearHistory };

// One step of a frame: a pass (index into RenderGraph::passes) or the first frame's clear of a
// history image (index = resource), preceded by its barriers, which are issued as one
// vkCmdPipelineBarrier2.
struct Step {
  StepKind kind = StepKind::Pass;
  uint32_t index = 0;
  std::vector<Barrier> barriers;
  bool operator==(const Step&) const = default;
};

struct FramePlan {
  std::vector<Step> steps;
  std::vector<Barrier> final_barriers;  // after the last step: outputs' final_access
  bool operator==(const FramePlan&) const = default;
  size_t barrier_count() const;
};

// What a resource needs from memory. Without a device, estimate_bytes() and no constraints.
struct MemoryNeed {
  VkDeviceSize size = 0;
  VkDeviceSize alignment = 1;
  uint32_t type_bits = ~0u;
};

struct MemorySlot {
  std::vector<uint32_t> resources;  // transients bound to this memory, first user first
  VkDeviceSize size = 0;
  VkDeviceSize alignment = 1;
  uint32_t type_bits = ~0u;
};

// First and last position in Plan::order where a resource is used; -1 when unused.
struct Lifetime {
  int first = -1;
  int last = -1;
};

struct CompileOptions {
  bool aliasing = true;  // let transient images with disjoint lifetimes share memory
  std::function<MemoryNeed(uint32_t resource)> memory_need;  // default: estimate_bytes
  // Persistent resources whose store already holds their key: they start frame 0 in their
  // resting state and their producers do not run. The others are (re)made on frame 0.
  std::vector<uint32_t> up_to_date;
};

struct Plan {
  std::vector<uint32_t> order;     // live passes, execution order (producers included)
  std::vector<uint32_t> culled;    // passes nothing needs
  std::vector<uint32_t> produced;  // persistent resources frame 0 makes (not up to date)
  std::vector<FramePlan> frames;
  std::vector<Lifetime> lifetimes;  // per resource
  std::vector<int> slot_of;         // per resource: memory slot, or -1
  std::vector<MemorySlot> slots;
  VkDeviceSize transient_bytes = 0;            // with the aliasing in effect
  VkDeviceSize transient_bytes_unaliased = 0;  // if every transient had its own memory

  const FramePlan& frame(uint64_t index) const {
    return frames[index < frames.size() ? index : frames.size() - 1];
  }
  bool is_live(uint32_t pass) const;
};

// Validates the declarations (throws GraphError naming pass and resource) and plans everything.
Plan compile(const RenderGraph& graph, const CompileOptions& options = {});

// The plan as text: passes in order, each barrier with stages, accesses and layouts, culled
// passes, memory slots and peak transient memory with and without aliasing.
std::string describe(const RenderGraph& graph, const Plan& plan);

}  // namespace nimbus
