// Pass-by-pass GPU timing: a timestamp after every render-graph pass (and one at the start of
// the frame), so a pass's time runs from the end of the previous pass to its own end, barriers
// included, and the passes add up to the frame. Timestamps are written at ALL_COMMANDS: lavapipe
// defers work until a barrier or flush, and a top-of-pipe timestamp would read too early.
//
// Query pools form a ring: frame f writes pool f % ring, and collect() reads the pools of
// finished frames without waiting, so capture never stalls the next frame. CPU record time per
// pass is measured around its execute callback.
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace nimbus {

class Context;

struct PassTiming {
  uint32_t pass = 0;  // index in RenderGraph::passes()
  std::string name;
  double gpu_begin_ms = 0;  // from the frame's first timestamp
  double gpu_ms = 0;
  double cpu_record_ms = 0;
};

struct FrameTiming {
  uint64_t frame = 0;
  std::vector<PassTiming> passes;  // in execution order
  double gpu_ms = 0;               // first to last timestamp
  double cpu_record_ms = 0;        // recording the whole command buffer
  double submit_host_ms = 0;       // host clock at submission, for the trace's time axis
};

class PassTimer {
 public:
  // `pass_names`: every pass the frames may record, by index (the names timings carry).
  PassTimer(const Context& context, std::vector<std::string> pass_names, uint32_t ring = 3);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  // Around recording pass `pass` into `cmd` (from the render graph's pass hook): its CPU record
  // time and the timestamp after it.
  void begin_pass();
  void end_pass(VkCommandBuffer cmd, uint32_t pass);

  // Around recording one frame into `cmd`. end_frame returns nothing yet: results arrive in
  // collect() once the GPU has finished that frame.
  void begin_frame(VkCommandBuffer cmd, uint64_t frame);
  void end_frame(VkCommandBuffer cmd);
  // Call when the frame's commands are submitted (host time axis of the trace); returns that
  // host time in milliseconds.
  double submitted();

  // Timings of every finished frame not collected before; never waits for the GPU.
  std::vector<FrameTiming> collect();

  // Milliseconds on the host clock since this timer was made.
  double host_ms() const;

 private:
  struct Slot {
    VkQueryPool pool = VK_NULL_HANDLE;
    bool pending = false;
    FrameTiming timing;       // names, CPU times; GPU times filled on collect
    uint32_t timestamps = 0;  // written this frame
  };
  void harvest();  // moves finished frames' timings into ready_

  const Context& context_;
  std::vector<std::string> pass_names_;
  std::vector<FrameTiming> ready_;
  uint32_t capacity_;
  double period_ns_;
  std::vector<Slot> slots_;
  size_t current_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point pass_start_, frame_start_;
};

}  // namespace nimbus
