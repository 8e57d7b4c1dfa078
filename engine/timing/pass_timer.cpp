#include "timing/pass_timer.h"

#include <algorithm>
#include <stdexcept>

#include "vk/check.h"
#include "vk/context.h"

namespace nimbus {

PassTimer::PassTimer(const Context& context, std::vector<std::string> pass_names, uint32_t ring)
    : context_(context),
      pass_names_(std::move(pass_names)),
      capacity_(static_cast<uint32_t>(pass_names_.size()) + 1),
      period_ns_(context.properties().limits.timestampPeriod),
      slots_(ring) {
  for (size_t i = 0; i < slots_.size(); ++i) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = capacity_;
    NIMBUS_VK(vkCreateQueryPool(context.device(), &info, nullptr, &slots_[i].pool));
    context.set_name(slots_[i].pool, VK_OBJECT_TYPE_QUERY_POOL,
                     "pass timestamps " + std::to_string(i));
  }
}

PassTimer::~PassTimer() {
  for (Slot& s : slots_) vkDestroyQueryPool(context_.device(), s.pool, nullptr);
}

double PassTimer::host_ms() const {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
      .count();
}

void PassTimer::begin_pass() {
  pass_start_ = std::chrono::steady_clock::now();
}

void PassTimer::end_pass(VkCommandBuffer cmd, uint32_t pass) {
  Slot& slot = slots_[current_];
  if (slot.timestamps >= capacity_) throw std::logic_error("PassTimer: more passes than planned");
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, slot.pool, slot.timestamps++);
  PassTiming t;
  t.pass = pass;
  t.name = pass_names_.at(pass);
  t.cpu_record_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pass_start_)
          .count();
  slot.timing.passes.push_back(std::move(t));
}

void PassTimer::begin_frame(VkCommandBuffer cmd, uint64_t frame) {
  current_ = frame % slots_.size();
  Slot& slot = slots_[current_];
  if (slot.pending) {
    // The ring came round before anyone collected: keep that frame's results for collect().
    harvest();
    if (slot.pending)
      throw std::logic_error("PassTimer: a query pool is reused before the GPU finished its frame");
  }
  slot.timing = FrameTiming{};
  slot.timing.frame = frame;
  slot.timestamps = 0;
  frame_start_ = std::chrono::steady_clock::now();
  vkCmdResetQueryPool(cmd, slot.pool, 0, capacity_);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, slot.pool, slot.timestamps++);
}

void PassTimer::end_frame(VkCommandBuffer) {
  Slot& slot = slots_[current_];
  slot.timing.cpu_record_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start_)
          .count();
  slot.pending = true;
}

double PassTimer::submitted() {
  return slots_[current_].timing.submit_host_ms = host_ms();
}

std::vector<FrameTiming> PassTimer::collect() {
  harvest();
  std::vector<FrameTiming> out = std::move(ready_);
  ready_.clear();
  std::sort(out.begin(), out.end(),
            [](const FrameTiming& a, const FrameTiming& b) { return a.frame < b.frame; });
  return out;
}

void PassTimer::harvest() {
  for (Slot& slot : slots_) {
    if (!slot.pending) continue;
    std::vector<uint64_t> values(size_t(slot.timestamps) * 2);
    VkResult r =
        vkGetQueryPoolResults(context_.device(), slot.pool, 0, slot.timestamps,
                              values.size() * sizeof(uint64_t), values.data(), 2 * sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
    if (r == VK_NOT_READY) continue;
    NIMBUS_VK(r);
    bool ready = true;
    for (uint32_t i = 0; i < slot.timestamps; ++i) ready = ready && values[2 * i + 1] != 0;
    if (!ready) continue;
    auto ms = [&](uint32_t i) { return double(values[2 * i] - values[0]) * period_ns_ * 1e-6; };
    for (size_t p = 0; p < slot.timing.passes.size(); ++p) {
      slot.timing.passes[p].gpu_begin_ms = ms(static_cast<uint32_t>(p));
      slot.timing.passes[p].gpu_ms =
          ms(static_cast<uint32_t>(p + 1)) - ms(static_cast<uint32_t>(p));
    }
    slot.timing.gpu_ms = ms(slot.timestamps - 1);
    slot.pending = false;
    ready_.push_back(std::move(slot.timing));
  }
}

}  // namespace nimbus
