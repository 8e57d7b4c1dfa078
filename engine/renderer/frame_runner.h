// The frame loop every command shares (render, profile, bench, the demo): build a graph against
// the persistent store, bind its host buffers, then per frame record, submit, wait and collect
// timings. One frame is in flight at a time (see vk/commands.h). The demo adds its window around
// it: it re-binds the swapchain image before each frame and passes the swapchain's semaphores.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graph/gpu_graph.h"
#include "renderer/host_buffers.h"
#include "timing/pass_timer.h"
#include "vk/commands.h"

namespace nimbus {

struct RunnerOptions {
  bool aliasing = true;  // let transients share memory (--no-aliasing turns it off)
  bool timing = false;   // timestamps around every pass (profile, bench, the demo's panel)
};

class FrameRunner {
 public:
  FrameRunner(const Context& context, Allocator& allocator, const Samplers& samplers,
              PipelineCache& pipelines, PersistentStore& store);
  ~FrameRunner();
  FrameRunner(const FrameRunner&) = delete;
  FrameRunner& operator=(const FrameRunner&) = delete;

  // Compiles `graph` and creates its resources, its persistent images from the store, binding
  // `buffers` (made for this graph) and, through `bind`, any other import (a swapchain image;
  // re-bind it through gpu() before each frame); replaces the previous graph once the GPU is done
  // with it, and counts frames from 0 again.
  void build(RenderGraph graph, HostBuffers buffers, const RunnerOptions& options = {},
             const std::function<void(GpuGraph&)>& bind = {});
  // Drops the graph (waits for the GPU first).
  void reset();
  bool built() const { return gpu_ != nullptr; }

  // Records frame(), submits it (waiting on `wait` and signalling `signal` when given: the
  // swapchain's semaphores), waits for it and advances frame(). Returns the host milliseconds
  // from submission to completion.
  double run_frame(VkSemaphore wait = VK_NULL_HANDLE, VkSemaphore signal = VK_NULL_HANDLE);
  // The timings of every finished frame not collected before (empty without options.timing).
  std::vector<FrameTiming> collect_timings();

  uint64_t frame() const { return frame_; }
  GpuGraph& gpu() { return *gpu_; }
  const GpuGraph& gpu() const { return *gpu_; }
  const HostBuffers& buffers() const { return *buffers_; }
  std::string plan_text() const;

 private:
  const Context& context_;
  Allocator& allocator_;
  const Samplers& samplers_;
  PipelineCache& pipelines_;
  PersistentStore& store_;
  CommandRunner commands_;
  std::unique_ptr<GpuGraph> gpu_;
  std::unique_ptr<HostBuffers> buffers_;
  std::unique_ptr<PassTimer> timer_;
  uint64_t frame_ = 0;
};

}  // namespace nimbus
